#include "check/dump_compare.hpp"

#include <algorithm>
#include <filesystem>
#include <set>

#include "fixed/hex_dump.hpp"
#include "util/error.hpp"

namespace fs = std::filesystem;

namespace hls4pc::check {

std::size_t DumpComparison::count(StreamStatus s) const {
    std::size_t n = 0;
    for (const auto& r : results) n += r.status == s;
    return n;
}

namespace {

// The producer's inputs: the streams of the same frame that its stage consumes.
std::string inputs_of(const DumpComparison& c, const StreamResult& first) {
    const DumpStream& s = c.expected.streams[first.stream];
    if (s.kind == "source") return "none";
    bool any = false, missing = false, different = false;
    for (const auto& r : c.results) {
        if (r.frame != first.frame || c.expected.streams[r.stream].consumer != s.stage) continue;
        any = true;
        missing |= r.status == StreamStatus::Missing;
        different |= r.status == StreamStatus::Different;
    }
    if (!any) return "unknown";  // a manifest without consumers
    return different ? "different" : missing ? "missing" : "identical";
}

}  // namespace

DumpComparison compare_dump_directories(const std::string& expected_dir, const std::string& actual_dir,
                                        std::size_t keep) {
    DumpComparison c;
    c.expected = read_dump_manifest(expected_dir);
    c.actual_dir = actual_dir;
    std::error_code ec;
    if (!fs::is_directory(actual_dir, ec)) throw InputError("--actual-dir " + actual_dir + ": not a directory");
    std::set<std::string> known;
    for (std::uint64_t f = 0; f < c.expected.frames; ++f)
        for (std::size_t i = 0; i < c.expected.streams.size(); ++i) {
            const DumpStream& s = c.expected.streams[i];
            const std::string rel = dump_stream_path(f, s);
            known.insert(rel);
            StreamResult r;
            r.frame = f;
            r.stream = i;
            const std::string actual = actual_dir + "/" + rel;
            if (fs::exists(actual, ec)) {
                const auto e = fx::read_hex_dump(expected_dir + "/" + rel, s.lanes, s.format.width, true);
                const auto a = fx::read_hex_dump(actual, s.lanes, s.format.width, true);
                r.comparison = compare_streams(e, a, keep);
                r.status = r.comparison.identical() ? StreamStatus::Identical : StreamStatus::Different;
            }
            c.results.push_back(std::move(r));
        }
    if (c.count(StreamStatus::Missing) == c.results.size())
        throw InputError("--actual-dir " + actual_dir + ": none of the " + std::to_string(c.results.size()) +
                         " streams of " + expected_dir + "/" + kDumpManifest + " is there (expected e.g. " +
                         actual_dir + "/" + dump_stream_path(0, c.expected.streams[0]) + ")");
    // The earliest differing stream in dataflow order, over all frames (the lowest frame on a tie).
    for (std::size_t i = 0; i < c.results.size(); ++i) {
        const auto& r = c.results[i];
        if (r.status != StreamStatus::Different) continue;
        if (!c.first || r.stream < c.results[c.first->result].stream) c.first = FirstDifference{i, ""};
    }
    if (c.first) c.first->inputs = inputs_of(c, c.results[c.first->result]);
    for (auto it = fs::recursive_directory_iterator(actual_dir, ec); !ec && it != fs::recursive_directory_iterator();
         it.increment(ec)) {
        if (!it->is_regular_file() || it->path().extension() != ".hex") continue;
        const std::string rel = fs::relative(it->path(), actual_dir).generic_string();
        if (!known.count(rel)) c.unexpected.push_back(rel);
    }
    std::sort(c.unexpected.begin(), c.unexpected.end());
    return c;
}

}  // namespace hls4pc::check
