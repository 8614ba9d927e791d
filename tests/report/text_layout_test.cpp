// The shared text-report helpers: 100-column wrapping, rates without exponents, whole counts
// as JSON integers.
#include <catch2/catch.hpp>

#include <sstream>

#include "report/text_layout.hpp"

using namespace hls4pc::report;

namespace {
std::vector<std::string> lines(const std::string& s) {
    std::vector<std::string> v;
    std::istringstream in(s);
    for (std::string l; std::getline(in, l);) v.push_back(l);
    return v;
}
}  // namespace

TEST_CASE("wrap: lines within the width, broken at spaces, continuation indented", "[report][text]") {
    std::string text;
    for (int i = 0; i < 40; ++i) text += "word" + std::to_string(i) + " ";
    const auto w = wrap(text, "note: s1.group: ", "      ", 60);
    const auto ls = lines(w);
    REQUIRE(ls.size() > 3);
    CHECK(ls[0].rfind("note: s1.group: word0 word1", 0) == 0);
    for (std::size_t i = 0; i < ls.size(); ++i) {
        CHECK(ls[i].size() <= 60);
        if (i) CHECK(ls[i].rfind("      word", 0) == 0);
    }
    // Nothing lost or reordered.
    std::string joined;
    for (const auto& l : ls) joined += l + " ";
    std::istringstream a(text), b(joined.substr(16));
    for (std::string x, y; a >> x;) {
        b >> y;
        CHECK(x == y);
    }
    // A word longer than a line stays whole; a short text is one line.
    CHECK(wrap(std::string(80, 'x'), "  ", "  ", 40) == "  " + std::string(80, 'x') + "\n");
    CHECK(wrap("short", "a: ", "   ") == "a: short\n");
}

TEST_CASE("rate_text: 4 significant digits, never an exponent", "[report][text]") {
    CHECK(rate_text(179.6791) == "179.7");
    CHECK(rate_text(990) == "990.0");
    CHECK(rate_text(35.2139) == "35.21");
    CHECK(rate_text(2.98405) == "2.984");
    CHECK(rate_text(0.0452137) == "0.04521");
    CHECK(rate_text(123456.7) == "123457");
    CHECK(rate_text(0) == "0.0");
}

TEST_CASE("count_json: whole counts are JSON integers, means stay fractional", "[report][text]") {
    CHECK(count_json(556547.0).is_number_integer());
    CHECK(count_json(556547.0).dump() == "556547");
    CHECK(count_json(648341504.0).dump() == "648341504");
    CHECK(count_json(556547.5).is_number_float());
    CHECK(count_json(556547.5).get<double>() == 556547.5);
}
