#include "report/crosscheck_report.hpp"

#include <cstdio>

namespace hls4pc::report {

namespace {
std::int64_t signed_raw(std::uint64_t bits, const fx::Format& f) {
    if (f.is_signed && f.width < 64 && ((bits >> (f.width - 1)) & 1)) bits |= ~std::uint64_t(0) << f.width;
    return (std::int64_t)bits;
}
std::string hex_of(std::uint64_t bits, int width) {
    char buf[40];
    std::snprintf(buf, sizeof buf, "0x%0*llx", (width + 3) / 4, (unsigned long long)bits);
    return buf;
}
std::string value_of(std::uint64_t bits, const fx::Format& f) {
    char buf[64];
    std::snprintf(buf, sizeof buf, "%.17g", f.to_double(signed_raw(bits, f)));
    return buf;
}
}  // namespace

std::string lane_text(std::uint64_t bits, const fx::Format& f) {
    return hex_of(bits, f.width) + " (" + value_of(bits, f) + ")";
}

void print_stream_comparison(std::ostream& out, const check::StreamComparison& c,
                             const fx::Format& f, int lanes) {
    out << "words compared: " << c.words_compared << " (expected " << c.expected_words << ", actual "
        << c.actual_words << ")\n";
    out << "lanes compared: " << c.lanes_compared << " (" << lanes << " lanes of " << f.str() << ")\n";
    out << "mismatching lanes: " << c.mismatching_lanes << " in " << c.mismatching_words << " words\n";
    if (c.length_differs())
        out << "LENGTH MISMATCH: expected " << c.expected_words << " words, actual " << c.actual_words
            << " words\n";
    if (!c.first.empty()) {
        out << "first " << c.first.size() << " mismatches (word, lane, expected, actual):\n";
        for (const auto& m : c.first)
            out << "  " << m.word << ", " << m.lane << ", " << lane_text(m.expected_bits, f) << ", "
                << lane_text(m.actual_bits, f) << "\n";
    }
    out << (c.identical() ? "result: IDENTICAL\n" : "result: DIFFERENT\n");
}

nlohmann::json stream_comparison_json(const check::StreamComparison& c, const fx::Format& f, int lanes) {
    nlohmann::json j;
    j["identical"] = c.identical();
    j["lanes"] = lanes;
    j["format"] = f.str();
    j["expected_words"] = c.expected_words;
    j["actual_words"] = c.actual_words;
    j["words_compared"] = c.words_compared;
    j["lanes_compared"] = c.lanes_compared;
    j["mismatching_lanes"] = c.mismatching_lanes;
    j["mismatching_words"] = c.mismatching_words;
    j["length_mismatch"] = c.length_differs();
    auto& arr = j["first_mismatches"] = nlohmann::json::array();
    for (const auto& m : c.first) {
        arr.push_back({{"word", m.word},
                       {"lane", m.lane},
                       {"expected_hex", hex_of(m.expected_bits, f.width)},
                       {"expected_value", f.to_double(signed_raw(m.expected_bits, f))},
                       {"actual_hex", hex_of(m.actual_bits, f.width)},
                       {"actual_value", f.to_double(signed_raw(m.actual_bits, f))}});
    }
    return j;
}

}  // namespace hls4pc::report
