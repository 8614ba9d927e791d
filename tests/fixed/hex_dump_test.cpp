#include <catch2/catch.hpp>

#include <fstream>
#include <random>
#include <sstream>

#include "fixed/hex_dump.hpp"
#include "fixed/packed_stream.hpp"
#include "support/paths.hpp"
#include "util/error.hpp"

using namespace hls4pc;

namespace {
fx::PackedStream parse(const std::string& text, int lanes, int bits) {
    std::istringstream in(text);
    return fx::parse_hex_dump(in, "dump.hex", lanes, bits);
}
}  // namespace

TEST_CASE("packed stream: lane 0 sits in the low bits, lanes straddle limbs", "[fixed][stream]") {
    fx::PackedStream s(3, 8);
    const std::int64_t raws[] = {-1, 2, 0x7f};
    s.append_lanes(raws);
    CHECK(fx::format_hex_word(s, 0) == "7f02ff");
    CHECK(s.lane(0, 0, true) == -1);
    CHECK(s.lane(0, 0, false) == 255);
    CHECK(s.lane(0, 2, true) == 127);

    // 7 lanes of 20 bits = 140 bits: lanes 3 and 6 cross 64-bit limb boundaries.
    std::mt19937_64 rng(1);
    fx::PackedStream w(7, 20);
    std::vector<std::int64_t> vals(7);
    for (int k = 0; k < 50; ++k) {
        for (auto& v : vals) v = (std::int64_t)(rng() % (1 << 20)) - (1 << 19);
        w.append_lanes(vals.data());
        for (int l = 0; l < 7; ++l) REQUIRE(w.lane((std::size_t)k, l, true) == vals[(std::size_t)l]);
    }
}

TEST_CASE("hex dump: write then read gives the same words, for words up to 4160 bits", "[fixed][stream]") {
    std::mt19937_64 rng(2);
    for (auto [lanes, bits] : {std::pair{1, 1}, {3, 8}, {64, 64}, {65, 64}, {520, 8}, {13, 7}}) {
        fx::PackedStream s(lanes, bits);
        std::vector<std::int64_t> vals((std::size_t)lanes);
        for (int k = 0; k < 20; ++k) {
            for (auto& v : vals) v = (std::int64_t)rng();
            s.append_lanes(vals.data());
        }
        std::ostringstream out;
        fx::write_hex_dump(out, s);
        const std::string text = out.str();
        const std::size_t first_len = text.find('\n');
        CHECK(first_len == (std::size_t)(lanes * bits + 3) / 4);  // zero padded to ceil(L*P/4) digits
        CHECK(parse(text, lanes, bits) == s);
    }
}

TEST_CASE("hex dump: accepted spellings", "[fixed][stream]") {
    const fx::PackedStream s = parse("0xFF\nAb\n0x0\n00000001\n1f\r\n\n\n", 2, 4);
    REQUIRE(s.size() == 5);
    CHECK(s.lane_bits_of(0, 0) == 0xf);
    CHECK(s.lane_bits_of(0, 1) == 0xf);
    CHECK(s.lane_bits_of(1, 0) == 0xb);
    CHECK(s.lane_bits_of(1, 1) == 0xa);
    CHECK(s.lane_bits_of(3, 0) == 1);
    CHECK(s.lane_bits_of(4, 1) == 1);
}

TEST_CASE("hex dump: every malformed line is an error with file and line", "[fixed][stream]") {
    struct Bad {
        const char* text;
        const char* where;
        const char* what;
    };
    const Bad bad[] = {
        {"ff\nfg\n", "dump.hex:2", "character 'g'"},
        {"ff\n0x\n", "dump.hex:2", "no hex digits"},
        {"1ff\n", "dump.hex:1", "9 bits wide, expected at most 8 bits"},
        {"ff\n\nff\n", "dump.hex:2", "empty line"},
        {"ff\n-1\n", "dump.hex:2", "character '-'"},
        {"0xff ff\n", "dump.hex:1", "character ' '"},
        {"", "dump.hex", "no words"},
        {"\n\n", "dump.hex", "no words"},
        {"ff;\n", "dump.hex:1", "character ';'"},
        {"0x100\n", "dump.hex:1", "9 bits wide"},
    };
    for (const auto& b : bad) {
        INFO(b.text);
        CHECK_THROWS_AS(parse(b.text, 2, 4), InputError);
        CHECK_THROWS_WITH(parse(b.text, 2, 4), Catch::Contains(b.where) && Catch::Contains(b.what));
    }
    // Word width not a multiple of 4: 5 bits allow "1f" but not "3f".
    CHECK_NOTHROW(parse("1f\n", 1, 5));
    CHECK_THROWS_WITH(parse("3f\n", 1, 5), Catch::Contains("6 bits wide"));
    // Leading zeros beyond the padding are fine; the value decides.
    CHECK_NOTHROW(parse("000000ff\n", 2, 4));
}

TEST_CASE("hex dump: files are written whole, missing files are named", "[fixed][stream]") {
    const auto dir = testsupport::scratch_dir("hexfile");
    fx::PackedStream s(2, 8);
    const std::int64_t v[] = {1, 2};
    s.append_lanes(v);
    const std::string path = (dir / "a.hex").string();
    fx::write_hex_dump(path, s);
    CHECK(fx::read_hex_dump(path, 2, 8) == s);
    CHECK_THROWS_WITH(fx::read_hex_dump((dir / "missing.hex").string(), 2, 8), Catch::Contains("missing.hex"));
    CHECK_THROWS_AS(fx::write_hex_dump((dir / "no/such/dir/x.hex").string(), s), InputError);
    CHECK_FALSE(std::filesystem::exists(dir / "no"));
    std::filesystem::remove_all(dir);
}
