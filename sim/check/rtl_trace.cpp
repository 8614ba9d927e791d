#include "check/rtl_trace.hpp"

#include <algorithm>
#include <chrono>
#include <map>
#include <optional>

#include "fixed/hex_dump.hpp"
#include "io/vcd_reader.hpp"
#include "util/atomic_file.hpp"
#include "util/did_you_mean.hpp"
#include "util/error.hpp"

namespace hls4pc::check {

namespace {

// A watched signal's value before the current time step and the one it is given in it:
// an edge samples the former, as the flip-flops do.
struct SignalSlot {
    io::VcdValue now, next;
    bool changed = false;
};

struct StreamHandles {
    int tdata = -1, tvalid = -1, tready = -1, tlast = -1;
    std::uint64_t words_per_frame = 0;
    std::uint64_t keep_words = 0;  // 0: all
    std::uint64_t in_frame = 0;  // transactions of the open frame
};

class TraceResolver {
public:
    explicit TraceResolver(io::VcdReader& r) : r_(r) {}
    // The slot of a map field's signal; `bits` 1 demands a scalar, 0 any width.
    int watch(const std::string& name, const std::string& where, int bits, int* width = nullptr) {
        const auto var = r_.find(name);
        if (!var) {
            std::vector<std::string> names;
            names.reserve(r_.vars().size());
            for (const auto& v : r_.vars()) names.push_back(v.name);
            throw InputError(where + ": '" + name + "' is not a signal of " + r_.path() +
                             " (full hierarchical name, dots between scopes)" + did_you_mean(name, names));
        }
        const io::VcdVar& v = r_.vars()[*var];
        if (bits == 1 && v.width != 1)
            throw InputError(where + ": '" + name + "' is " + std::to_string(v.width) + " bits wide in " + r_.path() +
                             ", expected a 1-bit handshake signal");
        if (width) *width = v.width;
        const auto known = slot_of_var_.find(*var);
        if (known != slot_of_var_.end()) return known->second;
        const int handle = r_.watch(*var);
        if (handle != (int)slot_of_var_.size())
            throw std::logic_error("VcdReader handles out of order");  // the reader numbers them in call order
        slot_of_var_[*var] = handle;
        return handle;
    }
    std::size_t slots() const { return slot_of_var_.size(); }

private:
    io::VcdReader& r_;
    std::map<std::size_t, int> slot_of_var_;
};

bool is_one(const io::VcdValue& v) { return v.width >= 1 && !v.bit_unknown(0) && v.bit(0); }
bool is_zero(const io::VcdValue& v) { return v.width >= 1 && !v.bit_unknown(0) && !v.bit(0); }

class TransactionCollector final : public io::VcdVisitor {
public:
    TransactionCollector(RtlTrace& t, std::vector<StreamHandles>& h, std::size_t slots, int clock, int reset,
                         bool reset_high)
        : t_(t), h_(h), slots_(slots), clock_(clock), reset_(reset), reset_high_(reset_high) {}

    void time(std::uint64_t) override { end_step(); }
    void change(int handle, const io::VcdValue& v) override {
        SignalSlot& s = slots_[(std::size_t)handle];
        s.next = v;
        s.changed = true;
    }
    void dump_off(bool off) override {
        off_next_ = off;
        t_.dumpoffs += off;
    }
    void finish() { end_step(); }

private:
    // The step's changes are all in: an edge if the clock went 0 -> 1, sampled on the values
    // before the step; then the step's values become the current ones.
    void end_step() {
        SignalSlot& clk = slots_[(std::size_t)clock_];
        if (clk.changed && is_zero(clk.now) && is_one(clk.next)) edge();
        for (SignalSlot& s : slots_)
            if (s.changed) {
                std::swap(s.now, s.next);
                s.changed = false;
            }
        off_ = off_next_;
    }
    void edge() {
        const std::uint64_t cycle = t_.edges++;
        if (off_) {
            ++t_.edges_dumped_off;
            return;
        }
        if (reset_ >= 0) {
            const io::VcdValue& r = slots_[(std::size_t)reset_].now;
            if (reset_high_ ? !is_zero(r) : !is_one(r)) {  // active, or unknown: nothing moves
                ++t_.edges_in_reset;
                return;
            }
        }
        for (std::size_t i = 0; i < h_.size(); ++i) sample(t_.streams[i], h_[i], cycle);
    }
    void sample(RtlStream& s, StreamHandles& h, std::uint64_t cycle) {
        const io::VcdValue& valid = slots_[(std::size_t)h.tvalid].now;
        const io::VcdValue* ready = h.tready >= 0 ? &slots_[(std::size_t)h.tready].now : nullptr;
        const bool v_known = !valid.bit_unknown(0), r_known = !ready || !ready->bit_unknown(0);
        const bool v = v_known && valid.bit(0), r = !ready || (r_known && ready->bit(0));
        if (!v_known || !r_known) ++s.unknown_handshakes;
        if (!(v && r)) {
            if (h.in_frame > 0) {  // inside a frame: the stream waited
                RtlFrame& f = s.frames.back();
                if (!v) ++f.idle;
                else ++f.blocked;
            }
            return;
        }
        const io::VcdValue& data = slots_[(std::size_t)h.tdata].now;
        const int bits = s.words.word_bits();
        const int limbs = s.words.limbs_per_word();
        word_.assign((std::size_t)limbs, 0);
        bool unknown = false;
        for (int l = 0; l < limbs; ++l) {
            const int keep = std::min(64, bits - 64 * l);
            const std::uint64_t mask = keep == 64 ? ~0ull : ((1ull << keep) - 1);
            word_[(std::size_t)l] = ((std::size_t)l < data.bits.size() ? data.bits[(std::size_t)l] : 0) & mask;
            unknown |= ((std::size_t)l < data.unknown.size() ? data.unknown[(std::size_t)l] : 0) & mask;
        }
        if (unknown && s.unknown_words++ == 0) s.first_unknown_cycle = cycle;
        if (h.in_frame == 0) {
            s.frames.emplace_back();
            s.frames.back().first = cycle;
        }
        RtlFrame& f = s.frames.back();
        f.last = cycle;
        ++f.words;
        const bool frame_ends = ++h.in_frame == h.words_per_frame;
        if (h.tlast >= 0) {
            const io::VcdValue& last = slots_[(std::size_t)h.tlast].now;
            const bool right = frame_ends ? is_one(last) : is_zero(last);
            if (!right && s.tlast_wrong++ == 0) s.first_tlast_wrong_word = s.transactions;
        }
        if (frame_ends) h.in_frame = 0;
        if (h.keep_words == 0 || s.transactions < h.keep_words) {
            s.words.append_word(word_.data());
            s.cycles.push_back(cycle);
        }
        ++s.transactions;
    }

    RtlTrace& t_;
    std::vector<StreamHandles>& h_;
    std::vector<SignalSlot> slots_;
    int clock_, reset_;
    bool reset_high_;
    bool off_ = false, off_next_ = false;
    std::vector<std::uint64_t> word_;
};

}  // namespace

RtlTrace read_rtl_trace(const std::string& vcd, const RtlTraceMap& map, const DumpManifest& expected,
                        const std::string& clock, std::uint64_t keep_frames,
                        const std::function<void(std::uint64_t, std::uint64_t)>& progress) {
    const auto start = std::chrono::steady_clock::now();
    RtlTrace t;
    t.vcd = vcd;
    t.map = map.file;
    t.clock = clock.empty() ? map.clock : clock;
    io::VcdReader reader(vcd);
    t.timescale = reader.timescale();
    TraceResolver resolve(reader);
    const int clk = resolve.watch(t.clock, clock.empty() ? map.clock_where : "--clock", 1);
    const int rst = map.reset.empty() ? -1 : resolve.watch(map.reset, map.reset_where, 1);

    // The map's streams in dataflow order.
    std::vector<const RtlStreamSignals*> order;
    for (const auto& s : map.streams) {
        if (!expected.find(s.name)) {
            std::vector<std::string> stems;
            for (const auto& e : expected.streams) stems.push_back(e.file.substr(0, e.file.size() - 4));
            throw InputError(s.where + ".name: '" + s.name + "' is not a stream of " + expected.dir + "/" +
                             kDumpManifest + " (a file stem such as '" + stems.front() + "')" +
                             did_you_mean(s.name, stems));
        }
        order.push_back(&s);
    }
    std::sort(order.begin(), order.end(), [&](auto* a, auto* b) {
        return expected.find(a->name)->index < expected.find(b->name)->index;
    });
    std::vector<StreamHandles> handles;
    for (const RtlStreamSignals* s : order) {
        const DumpStream& d = *expected.find(s->name);
        if (d.words == 0) throw InputError(s->where + ".name: '" + s->name + "' carries no words a frame");
        RtlStream r;
        r.stream = (std::size_t)(&d - expected.streams.data());
        r.tdata = s->tdata;
        r.words = fx::PackedStream(d.lanes, d.format.width);
        r.has_tlast = !s->tlast.empty();
        StreamHandles h;
        h.words_per_frame = d.words;
        h.keep_words = keep_frames * d.words;
        h.tdata = resolve.watch(s->tdata, s->where + ".tdata", 0, &r.tdata_bits);
        if (r.tdata_bits < r.words.word_bits())
            throw InputError(s->where + ".tdata: '" + s->tdata + "' is " + std::to_string(r.tdata_bits) +
                             " bits wide, expected at least the stream's " + std::to_string(d.lanes) + " lanes x " +
                             std::to_string(d.format.width) + " = " + std::to_string(r.words.word_bits()) + " bits");
        h.tvalid = resolve.watch(s->tvalid, s->where + ".tvalid", 1);
        if (!s->tready.empty()) h.tready = resolve.watch(s->tready, s->where + ".tready", 1);
        if (!s->tlast.empty()) h.tlast = resolve.watch(s->tlast, s->where + ".tlast", 1);
        t.streams.push_back(std::move(r));
        handles.push_back(h);
    }
    TransactionCollector collect(t, handles, resolve.slots(), clk, rst, map.reset_active_high);
    reader.read(collect, [&](std::uint64_t bytes, std::uint64_t total) {
        t.bytes = bytes;
        if (progress) progress(bytes, total);
    });
    collect.finish();
    if (t.edges == 0)
        throw InputError(vcd + ": the clock '" + t.clock + "' never rises (0 -> 1) in the trace" +
                         (clock.empty() ? " (" + map.clock_where + ")" : std::string(" (--clock)")) +
                         ": expected the clock of the mapped streams");
    t.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    return t;
}

fx::PackedStream rtl_frame_words(const RtlStream& s, const DumpManifest& m, std::uint64_t frame) {
    const std::uint64_t w = m.streams[s.stream].words;
    fx::PackedStream out(s.words.lanes(), s.words.lane_bits());
    const std::uint64_t begin = frame * w, end = std::min<std::uint64_t>((frame + 1) * w, s.words.size());
    for (std::uint64_t i = begin; i < end; ++i) out.append_word(s.words.word(i));
    return out;
}

void write_rtl_dump(StagedDirectory& out, const RtlTrace& t, const DumpManifest& expected) {
    DumpManifest m;
    m.model = expected.model;
    m.hw = expected.hw;
    m.weights = expected.weights;
    m.source = "rtl-vcd " + t.vcd + " (map " + t.map + ")";
    std::uint64_t frames = 0;
    for (const auto& s : t.streams) {
        const std::uint64_t w = expected.streams[s.stream].words;
        frames = std::max<std::uint64_t>(frames, (s.words.size() + w - 1) / w);
    }
    m.frames = std::max<std::uint64_t>(frames, 1);
    for (const auto& s : t.streams) {
        DumpStream d = expected.streams[s.stream];
        d.cycles.clear();
        for (std::uint64_t f = 0; f < s.frames.size() && f * d.words < s.words.size(); ++f)
            d.cycles.push_back(FrameCycles{s.frames[f].first, s.frames[f].last});
        const std::string stem = d.file.substr(0, d.file.size() - 4);
        const std::uint64_t kept_frames = (s.words.size() + d.words - 1) / d.words;
        for (std::uint64_t f = 0; f < kept_frames; ++f) {
            fx::write_hex_dump(out.path(dump_stream_path(f, d)), rtl_frame_words(s, expected, f));
            const std::uint64_t begin = f * d.words, end = std::min<std::uint64_t>((f + 1) * d.words, s.cycles.size());
            write_file_atomically(out.path(std::to_string(f) + "/" + stem + ".cycles"), [&](std::ostream& o) {
                for (std::uint64_t i = begin; i < end; ++i) o << s.cycles[i] << "\n";
            });
        }
        m.streams.push_back(std::move(d));
    }
    write_file_atomically(out.path(kDumpManifest), [&](std::ostream& o) { o << dump_manifest_text(m); });
}

}  // namespace hls4pc::check
