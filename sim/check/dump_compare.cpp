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

DumpComparison compare_dump_streams(DumpManifest expected, const std::string& actual_name,
                                    const std::vector<std::size_t>& streams, const ActualStreamSource& actual,
                                    std::size_t keep) {
    DumpComparison c;
    c.expected = std::move(expected);
    c.actual_dir = actual_name;
    std::vector<std::size_t> which = streams;
    if (which.empty())
        for (std::size_t i = 0; i < c.expected.streams.size(); ++i) which.push_back(i);
    const std::string& dir = c.expected.dir;
    for (std::uint64_t f = 0; f < c.expected.frames; ++f)
        for (std::size_t i : which) {
            const DumpStream& s = c.expected.streams.at(i);
            StreamResult r;
            r.frame = f;
            r.stream = i;
            if (const auto a = actual(f, i)) {
                const auto e = fx::read_hex_dump(dir + "/" + dump_stream_path(f, s), s.lanes, s.format.width, true);
                r.comparison = compare_streams(e, *a, keep);
                r.status = r.comparison.identical() ? StreamStatus::Identical : StreamStatus::Different;
            }
            c.results.push_back(std::move(r));
        }
    // The earliest differing stream in dataflow order, over all frames (the lowest frame on a tie).
    for (std::size_t i = 0; i < c.results.size(); ++i) {
        const auto& r = c.results[i];
        if (r.status != StreamStatus::Different) continue;
        if (!c.first || r.stream < c.results[c.first->result].stream) c.first = FirstDifference{i, ""};
    }
    if (c.first) c.first->inputs = inputs_of(c, c.results[c.first->result]);
    return c;
}

DumpComparison compare_dump_directories(const std::string& expected_dir, const std::string& actual_dir,
                                        std::size_t keep) {
    DumpManifest m = read_dump_manifest(expected_dir);
    std::error_code ec;
    if (!fs::is_directory(actual_dir, ec)) throw InputError("--actual-dir " + actual_dir + ": not a directory");
    std::set<std::string> known;
    for (std::uint64_t f = 0; f < m.frames; ++f)
        for (const auto& s : m.streams) known.insert(dump_stream_path(f, s));
    const std::string first_path = dump_stream_path(0, m.streams[0]);
    const std::vector<DumpStream> streams = m.streams;  // m moves into the comparison
    DumpComparison c = compare_dump_streams(
        std::move(m), actual_dir, {}, [&](std::uint64_t f, std::size_t i) -> std::optional<fx::PackedStream> {
            const DumpStream& s = streams[i];
            const std::string path = actual_dir + "/" + dump_stream_path(f, s);
            std::error_code e;
            if (!fs::exists(path, e)) return std::nullopt;
            return fx::read_hex_dump(path, s.lanes, s.format.width, true);
        },
        keep);
    if (c.count(StreamStatus::Missing) == c.results.size())
        throw InputError("--actual-dir " + actual_dir + ": none of the " + std::to_string(c.results.size()) +
                         " streams of " + expected_dir + "/" + kDumpManifest + " is there (expected e.g. " +
                         actual_dir + "/" + first_path + ")");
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
