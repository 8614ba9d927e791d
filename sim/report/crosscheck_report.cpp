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
nlohmann::json mismatch_json(const check::LaneMismatch& m, const fx::Format& f) {
    return {{"word", m.word},      // from 0
            {"line", m.word + 1},  // of the hex file (one word a line)
            {"lane", m.lane},      // from 0, lane 0 in the low bits
            {"expected_hex", hex_of(m.expected_bits, f.width)},
            {"expected_value", f.to_double(signed_raw(m.expected_bits, f))},
            {"actual_hex", hex_of(m.actual_bits, f.width)},
            {"actual_value", f.to_double(signed_raw(m.actual_bits, f))}};
}
// A stream of a dump directory: with its pixel and channel (null when the layout is unknown).
nlohmann::json mismatch_json(const check::LaneMismatch& m, const check::DumpStream& s) {
    nlohmann::json j = mismatch_json(m, s.format);
    const auto place = check::lane_place(s, m.word, m.lane);
    j["pixel"] = place ? nlohmann::json(place->pixel) : nlohmann::json(nullptr);
    j["channel"] = place ? nlohmann::json(place->channel) : nlohmann::json(nullptr);
    return j;
}

const char* status_name(check::StreamStatus s) {
    return s == check::StreamStatus::Identical ? "identical" : s == check::StreamStatus::Different ? "different" : "missing";
}

// "word 12 lane 3 (pixel 3, channel 3): expected 0x1f (0.96875), actual 0x1e (0.9375)" —
// "(layout unknown)" when the manifest gives no channels — or the length difference.
std::string first_mismatch_text(const check::StreamComparison& c, const check::DumpStream& s) {
    if (!c.first.empty()) {
        const auto& m = c.first.front();
        const auto place = check::lane_place(s, m.word, m.lane);
        const std::string where = place ? "pixel " + std::to_string(place->pixel) + ", channel " +
                                              std::to_string(place->channel)
                                        : std::string("layout unknown");
        return "word " + std::to_string(m.word) + " lane " + std::to_string(m.lane) + " (" + where +
               "): expected " + lane_text(m.expected_bits, s.format) + ", actual " +
               lane_text(m.actual_bits, s.format) + " (line " + std::to_string(m.word + 1) + " of the file; words and lanes from 0)";
    }
    if (c.length_differs())
        return "the first " + std::to_string(c.words_compared) + " words agree; expected " +
               std::to_string(c.expected_words) + " words, actual " + std::to_string(c.actual_words);
    return "-";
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
        out << "first " << c.first.size()
            << " mismatches (word, lane, expected, actual; word and lane from 0, word w is line w + 1):\n";
        for (const auto& m : c.first)
            out << "  " << m.word << ", " << m.lane << ", " << lane_text(m.expected_bits, f) << ", "
                << lane_text(m.actual_bits, f) << "\n";
    }
    out << (c.identical() ? "result: IDENTICAL\n" : "result: DIFFERENT\n");
}

nlohmann::json stream_comparison_json(const check::StreamComparison& c, const fx::Format& f, int lanes) {
    nlohmann::json j;
    j["schema"] = kCrosscheckSchema;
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
    for (const auto& m : c.first) arr.push_back(mismatch_json(m, f));
    return j;
}

void print_dump_comparison(std::ostream& out, const check::DumpComparison& c, bool result_line) {
    const auto& m = c.expected;
    out << "expected: " << m.dir << " (" << m.frames << " frames x " << m.streams.size() << " streams; " << m.source
        << " run of " << m.model << " on " << m.hw << ", weights " << m.weights << ")\n";
    out << "actual:   " << c.actual_dir << "\n";
    if (c.first) {
        const auto& r = c.results[c.first->result];
        const auto& s = m.streams[r.stream];
        out << "FIRST DIFFERENCE (dataflow order): stage " << s.stage << " (" << s.kind << "), output " << s.port
            << ", stream " << s.file << ", frame " << r.frame << "\n  " << first_mismatch_text(r.comparison, s)
            << "\n  ";
        if (c.first->inputs == "identical")
            out << "its inputs are identical: look inside " << s.stage << "\n";
        else if (c.first->inputs == "none")
            out << "this is the point input: the two sides were fed different clouds\n";
        else
            out << "its inputs were not all compared (" << c.first->inputs << "): dump them to locate it further\n";
    }
    char line[160];
    std::snprintf(line, sizeof line, "%-5s %-40s %-18s %-10s %s\n", "frame", "stream", "words", "lanes off",
                  "first mismatch");
    out << line;
    for (const auto& r : c.results) {
        const auto& s = m.streams[r.stream];
        if (r.status == check::StreamStatus::Missing) {
            std::snprintf(line, sizeof line, "%-5llu %-40s missing in the actual directory\n",
                          (unsigned long long)r.frame, s.file.c_str());
            out << line;
            continue;
        }
        const auto& k = r.comparison;
        const std::string words = k.length_differs() ? std::to_string(k.expected_words) + " vs " +
                                                           std::to_string(k.actual_words)
                                                     : std::to_string(k.words_compared);
        std::snprintf(line, sizeof line, "%-5llu %-40s %-18s %-10llu ", (unsigned long long)r.frame, s.file.c_str(),
                      words.c_str(), (unsigned long long)k.mismatching_lanes);
        out << line << first_mismatch_text(k, s) << "\n";
    }
    for (const auto& u : c.unexpected) out << "not in the manifest (ignored): " << u << "\n";
    out << "summary: " << c.results.size() << " streams, " << c.count(check::StreamStatus::Identical)
        << " identical, " << c.count(check::StreamStatus::Different) << " different, "
        << c.count(check::StreamStatus::Missing) << " missing\n";
    if (result_line)
        out << (c.identical() ? "result: IDENTICAL" : "result: DIFFERENT")
            << (c.count(check::StreamStatus::Missing) ? " (in the streams present)\n" : "\n");
}

nlohmann::json dump_comparison_json(const check::DumpComparison& c) {
    const auto& m = c.expected;
    nlohmann::json j = {{"schema", kCrosscheckSchema},
                        {"identical", c.identical()},
                        {"expected_dir", m.dir},
                        {"actual_dir", c.actual_dir},
                        {"frames", m.frames},
                        {"streams_compared", c.results.size() - c.count(check::StreamStatus::Missing)},
                        {"streams_identical", c.count(check::StreamStatus::Identical)},
                        {"streams_different", c.count(check::StreamStatus::Different)},
                        {"streams_missing", c.count(check::StreamStatus::Missing)},
                        {"unexpected_files", c.unexpected}};
    j["first_difference"] = nullptr;
    if (c.first) {
        const auto& r = c.results[c.first->result];
        const auto& s = m.streams[r.stream];
        nlohmann::json f = {{"stage", s.stage}, {"kind", s.kind},     {"port", s.port},
                            {"stream", s.file}, {"frame", r.frame},   {"inputs", c.first->inputs},
                            {"length_mismatch", r.comparison.length_differs()}};
        f["mismatch"] = r.comparison.first.empty() ? nlohmann::json(nullptr) : mismatch_json(r.comparison.first[0], s);
        j["first_difference"] = f;
    }
    auto& arr = j["streams"] = nlohmann::json::array();
    std::vector<std::string> missing;
    for (const auto& r : c.results) {
        const auto& s = m.streams[r.stream];
        nlohmann::json e = {{"frame", r.frame}, {"stream", s.file}, {"stage", s.stage},
                            {"port", s.port},   {"status", status_name(r.status)}};
        if (r.status == check::StreamStatus::Missing) {
            missing.push_back(check::dump_stream_path(r.frame, s));
        } else {
            const auto& k = r.comparison;
            e["expected_words"] = k.expected_words;
            e["actual_words"] = k.actual_words;
            e["words_compared"] = k.words_compared;
            e["mismatching_lanes"] = k.mismatching_lanes;
            e["mismatching_words"] = k.mismatching_words;
            e["length_mismatch"] = k.length_differs();
            e["first_mismatches"] = nlohmann::json::array();
            for (const auto& x : k.first) e["first_mismatches"].push_back(mismatch_json(x, s));
        }
        arr.push_back(e);
    }
    j["missing"] = missing;
    return j;
}

}  // namespace hls4pc::report
