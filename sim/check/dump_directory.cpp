#include "check/dump_directory.hpp"

#include <algorithm>
#include <cstdio>
#include <fstream>
#include <nlohmann/json.hpp>

#include "fixed/hex_dump.hpp"
#include "util/atomic_file.hpp"
#include "util/error.hpp"

namespace hls4pc::check {

std::vector<DumpStream> dump_streams(const graph::Graph& g, std::vector<int>* channel_of) {
    std::vector<int> order(g.channels.size());
    for (std::size_t i = 0; i < order.size(); ++i) order[i] = (int)i;
    // Producers in topological order (the source first), then by output port.
    std::stable_sort(order.begin(), order.end(), [&](int a, int b) {
        const auto& ca = g.channels[a];
        const auto& cb = g.channels[b];
        return std::pair(ca.producer, ca.producer_port) < std::pair(cb.producer, cb.producer_port);
    });
    const int digits = std::max<int>(3, (int)std::to_string(order.size() - 1).size());
    std::vector<DumpStream> out;
    for (std::size_t i = 0; i < order.size(); ++i) {
        const auto& c = g.channels[order[i]];
        DumpStream s;
        s.index = (int)i;
        s.stage = c.producer < 0 ? "input" : g.stages[c.producer].name;
        s.kind = c.producer < 0 ? "source" : g.stages[c.producer].kind();
        s.port = "out" + std::to_string(c.producer_port);
        s.consumer = c.consumer < 0 ? "output" : g.stages[c.consumer].name;
        s.consumer_port = "in" + std::to_string(c.consumer_port);
        s.channel = c.name;
        s.lanes = c.lanes;
        s.format = c.format;
        s.words = c.tokens_per_frame * (std::uint64_t)c.words_per_token;
        // A token is one pixel of values_per_token channels, channels / lanes words with
        // lane 0 the lowest channel (kernels/kernel_common.hpp): pixel-major, in order.
        s.channels = c.values_per_token % c.lanes == 0 ? c.values_per_token : 0;
        std::string idx = std::to_string(i);
        idx.insert(0, (std::size_t)std::max<int>(0, digits - (int)idx.size()), '0');
        s.file = idx + "_" + s.stage + "_" + s.port + ".hex";
        out.push_back(std::move(s));
    }
    if (channel_of) *channel_of = order;
    return out;
}

std::string dump_stream_path(std::uint64_t frame, const DumpStream& s) { return std::to_string(frame) + "/" + s.file; }

std::optional<LanePlace> lane_place(const DumpStream& s, std::uint64_t word, int lane) {
    if (s.channels <= 0 || s.lanes <= 0 || s.channels % s.lanes != 0) return std::nullopt;
    const std::uint64_t words_per_pixel = (std::uint64_t)(s.channels / s.lanes);
    return LanePlace{word / words_per_pixel, (int)(word % words_per_pixel) * s.lanes + lane};
}

std::string dump_manifest_text(const DumpManifest& dm) {
    nlohmann::json m = {{"schema", kDumpSchema},      {"model", dm.model}, {"hw", dm.hw},
                        {"weights", dm.weights}, {"source", dm.source}, {"frames", dm.frames}};
    auto& arr = m["streams"] = nlohmann::json::array();
    for (const auto& s : dm.streams) {
        arr.push_back({{"index", s.index},
                       {"file", s.file},
                       {"stage", s.stage},
                       {"kind", s.kind},
                       {"port", s.port},
                       {"consumer", s.consumer},
                       {"consumer_port", s.consumer_port},
                       {"channel", s.channel},
                       {"lanes", s.lanes},
                       {"format", s.format.str()},
                       {"lane_bits", s.format.width},
                       {"word_bits", s.lanes * s.format.width},
                       {"words", s.words}});
        if (s.channels > 0) arr.back()["channels"] = s.channels;  // absent: layout unknown
        if (!s.cycles.empty()) {
            auto& c = arr.back()["cycles"] = nlohmann::json::array();
            for (const auto& f : s.cycles) c.push_back({f.first, f.last});
        }
    }
    if (!dm.stages.empty()) {
        auto& st = m["stages"] = nlohmann::json::array();
        for (const auto& s : dm.stages)
            st.push_back({{"stage", s.stage},
                          {"kind", s.kind},
                          {"schedule", s.schedule},
                          {"cycles_per_frame", s.cycles_per_frame},
                          {"cycles_ideal", s.cycles_ideal}});
    }
    return m.dump(2) + "\n";
}

namespace {
DumpManifest graph_manifest(const graph::Graph& g, std::uint64_t frames, const std::string& source,
                            std::vector<DumpStream> streams) {
    DumpManifest m;
    m.model = g.model_name;
    m.hw = g.hw_name;
    m.weights = g.weights_source;
    m.source = source;
    m.frames = frames;
    m.streams = std::move(streams);
    return m;
}
}  // namespace

std::string dump_manifest_text(const graph::Graph& g, std::uint64_t frames, const std::string& source) {
    return dump_manifest_text(graph_manifest(g, frames, source, dump_streams(g)));
}

const DumpStream* DumpManifest::find(const std::string& stem) const {
    for (const auto& s : streams)
        if (s.file == stem + ".hex" || s.file == stem) return &s;
    return nullptr;
}

DumpWriter::DumpWriter(StagedDirectory& out, const graph::Graph& g, std::uint64_t frames, std::string source)
    : out_(out), g_(g), frames_(frames), source_(std::move(source)), stream_of_channel_(g.channels.size(), -1) {
    std::vector<int> channel_of;
    streams_ = dump_streams(g, &channel_of);
    for (std::size_t s = 0; s < channel_of.size(); ++s) stream_of_channel_[(std::size_t)channel_of[s]] = (int)s;
}

void DumpWriter::stream_done(std::uint64_t frame, std::size_t channel, kernels::Frame&& values) noexcept {
    if (failure_) return;  // the first failure is the one reported
    try {
        const DumpStream& s = streams_.at((std::size_t)stream_of_channel_.at(channel));
        if (frame >= frames_) throw std::logic_error("dump of " + s.channel + ": frame " + std::to_string(frame) +
                                                     " beyond the " + std::to_string(frames_) + " dumped");
        if (values.size() != s.words * (std::uint64_t)s.lanes)
            throw std::logic_error("dump of " + s.channel + " frame " + std::to_string(frame) + ": " +
                                   std::to_string(values.size()) + " values, the graph says " +
                                   std::to_string(s.words * (std::uint64_t)s.lanes));
        fx::write_hex_dump(out_.path(dump_stream_path(frame, s)), kernels::pack(values, s.lanes, s.format));
        ++written_;
    } catch (...) {
        failure_ = std::current_exception();
    }
}

void DumpWriter::stream_cycles(std::uint64_t frame, std::size_t channel, std::uint64_t first,
                               std::uint64_t last) noexcept {
    if (failure_) return;
    try {
        DumpStream& s = streams_.at((std::size_t)stream_of_channel_.at(channel));
        if (frame >= frames_) return;
        if (s.cycles.size() < frames_) s.cycles.resize(frames_);
        s.cycles[frame] = FrameCycles{first, last};
    } catch (...) {
        failure_ = std::current_exception();
    }
}

void DumpWriter::finish() {
    if (failure_) std::rethrow_exception(failure_);
    // Each (frame, stream) comes once, so a count short of all of them means some never came.
    if (written_ != frames_ * streams_.size())
        throw std::logic_error("dump: " + std::to_string(written_) + " streams written, expected " +
                               std::to_string(frames_) + " frames x " + std::to_string(streams_.size()) +
                               " streams (a simulator bug)");
    DumpManifest m = graph_manifest(g_, frames_, source_, streams_);  // streams_ hold the cycles
    m.stages = stages_;
    write_file_atomically(out_.path(kDumpManifest), [&](std::ostream& o) { o << dump_manifest_text(m); });
}

namespace {

[[noreturn]] void bad(const std::string& where, const std::string& what) { throw InputError(where + ": " + what); }

template <typename T>
T field(const nlohmann::json& j, const char* key, const std::string& where, T lo, T hi) {
    if (!j.contains(key)) bad(where, std::string("missing field '") + key + "'");
    const auto& v = j[key];
    if (!v.is_number_integer()) bad(where + "." + key, "got " + v.dump() + ", expected an integer");
    const auto n = v.get<long long>();
    if (n < (long long)lo || n > (long long)hi)
        bad(where + "." + key, "got " + std::to_string(n) + ", expected " + std::to_string(lo) + ".." + std::to_string(hi));
    return (T)n;
}

std::string optional_text(const nlohmann::json& j, const char* key) {
    return j.contains(key) && j[key].is_string() ? j[key].get<std::string>() : std::string();
}

std::string text(const nlohmann::json& j, const char* key, const std::string& where) {
    if (!j.contains(key)) bad(where, std::string("missing field '") + key + "'");
    if (!j[key].is_string()) bad(where + "." + key, "got " + j[key].dump() + ", expected a string");
    return j[key].get<std::string>();
}

}  // namespace

DumpManifest read_dump_manifest(const std::string& dir) {
    const std::string path = dir + "/" + kDumpManifest;
    std::ifstream in(path);
    if (!in) throw InputError(path + ": cannot open (a dump directory holds the manifest.json `run --dump-dir` writes)");
    nlohmann::json j;
    try {
        j = nlohmann::json::parse(in);
    } catch (const nlohmann::json::parse_error& e) {
        throw InputError(path + ": not valid JSON (" + e.what() + ")");
    }
    if (!j.is_object()) bad(path, "expected a JSON object");
    if (text(j, "schema", path) != kDumpSchema)
        bad(path + ".schema", "got '" + j["schema"].get<std::string>() + "', expected '" + kDumpSchema + "'");
    DumpManifest m;
    m.dir = dir;
    m.frames = field<std::uint64_t>(j, "frames", path, 1, 1000000);
    m.model = optional_text(j, "model");
    m.hw = optional_text(j, "hw");
    m.weights = optional_text(j, "weights");
    m.source = optional_text(j, "source");
    if (!j.contains("streams") || !j["streams"].is_array() || j["streams"].empty())
        bad(path + ".streams", "expected a non-empty array of streams");
    for (std::size_t i = 0; i < j["streams"].size(); ++i) {
        const auto& e = j["streams"][i];
        const std::string where = path + ".streams[" + std::to_string(i) + "]";
        if (!e.is_object()) bad(where, "expected an object");
        DumpStream s;
        s.index = (int)i;
        s.file = text(e, "file", where);
        if (s.file.empty() || s.file.find('/') != std::string::npos || s.file.find('\\') != std::string::npos ||
            s.file == "." || s.file == "..")
            bad(where + ".file", "got '" + s.file + "', expected a file name inside the frame directory");
        s.stage = text(e, "stage", where);
        s.port = text(e, "port", where);
        s.kind = optional_text(e, "kind");
        s.consumer = optional_text(e, "consumer");
        s.consumer_port = optional_text(e, "consumer_port");
        s.channel = optional_text(e, "channel");
        s.lanes = field<int>(e, "lanes", where, 1, 1 << 16);
        try {
            s.format = fx::Format::parse(text(e, "format", where));
        } catch (const InputError& err) {
            bad(where + ".format", err.what());
        }
        if ((long long)s.lanes * s.format.width > (1 << 20))
            bad(where, std::to_string(s.lanes) + " lanes of " + std::to_string(s.format.width) +
                           " bits exceed the 2^20-bit word limit");
        s.words = field<std::uint64_t>(e, "words", where, 0, std::uint64_t(1) << 40);
        // Optional: manifests written before it have no pixel layout (crosscheck says so).
        if (e.contains("channels")) {
            s.channels = field<int>(e, "channels", where, 1, 1 << 24);
            if (s.channels % s.lanes != 0)
                bad(where + ".channels", "got " + std::to_string(s.channels) + ", expected a multiple of lanes (" +
                                             std::to_string(s.lanes) + "): a pixel is whole words");
            if (s.words % (std::uint64_t)(s.channels / s.lanes) != 0)
                bad(where + ".channels", "got " + std::to_string(s.channels) + ": " + std::to_string(s.words) +
                                             " words are not whole pixels of " + std::to_string(s.channels / s.lanes) +
                                             " words (channels / lanes)");
        }
        if (e.contains("cycles")) {
            const auto& c = e["cycles"];
            if (!c.is_array() || c.size() > m.frames)
                bad(where + ".cycles", "expected an array of at most " + std::to_string(m.frames) +
                                           " [first, last] pairs (a frame each)");
            for (std::size_t f = 0; f < c.size(); ++f) {
                const auto& p = c[f];
                if (!p.is_array() || p.size() != 2 || !p[0].is_number_unsigned() || !p[1].is_number_unsigned() ||
                    p[0].get<std::uint64_t>() > p[1].get<std::uint64_t>())
                    bad(where + ".cycles[" + std::to_string(f) + "]",
                        "got " + p.dump() + ", expected [first, last] cycles, first <= last");
                s.cycles.push_back(FrameCycles{p[0].get<std::uint64_t>(), p[1].get<std::uint64_t>()});
            }
        }
        for (const auto& o : m.streams)
            if (o.file == s.file) bad(where + ".file", "'" + s.file + "' appears twice");
        m.streams.push_back(std::move(s));
    }
    if (j.contains("stages")) {
        if (!j["stages"].is_array()) bad(path + ".stages", "expected an array of stages");
        for (std::size_t i = 0; i < j["stages"].size(); ++i) {
            const auto& e = j["stages"][i];
            const std::string where = path + ".stages[" + std::to_string(i) + "]";
            if (!e.is_object()) bad(where, "expected an object");
            StageCycles c;
            c.stage = text(e, "stage", where);
            c.kind = optional_text(e, "kind");
            c.schedule = optional_text(e, "schedule");
            c.cycles_per_frame = field<std::uint64_t>(e, "cycles_per_frame", where, 0, std::uint64_t(1) << 50);
            c.cycles_ideal = e.contains("cycles_ideal")
                                 ? field<std::uint64_t>(e, "cycles_ideal", where, 0, std::uint64_t(1) << 50)
                                 : 0;
            m.stages.push_back(std::move(c));
        }
    }
    return m;
}

}  // namespace hls4pc::check
