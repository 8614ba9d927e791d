// Grouper. As written, the PointMLP-Lite grouper is the library's grouper_urs (urs.hpp:289):
// UNROLL factor=PEs on its loops and no PIPELINE pragma anywhere; pts/emb_buf cyclic-
// partitioned by PEs (the X unrolled accesses in X banks), dists/idxs block-partitioned by
// PEs (the X accesses i..i+X-1 in one bank of two ports), idx_array complete (registers,
// dynamically indexed: muxes), the selection scan's best/bidx a chain of X compare/selects.
// Ideal (spec section 8): N read cycles; URS N index inits + N-1 shuffle steps (FPS: per
// sample a distance update and an argmax pass, each ceil(N/X)); then per group ceil(N/X)
// distance cycles, the selection sum_k ceil((N-k)/X) (insertion sort: none), K neighbour
// vectors one a cycle — every cycle at latency.ii, latency.depth once a frame.
// grouper_fps and the insertion-sort grouper are timed by section 8's loops only (their
// as-written loops are not modelled; the report says so).
#include "timing/models.hpp"

namespace hls4pc::timing {
namespace {


class GrouperLatency final : public LatencyModel {
public:
    std::vector<std::string> loops() const override {
        return {"as written (grouper_urs, urs.hpp:289; no PIPELINE pragma, UNROLL factor=PEs): read ceil(N/X) x X points; init ceil(N/X); "
                "shuffle ceil((N-1)/X) (a divider and X dependent swaps an iteration); sample ceil(G/X)",
                "group G: center; dist ceil(N/X) (X writes into one block bank); select K x (scan ceil((N-k)/X): X reads of one bank, "
                "a chain of X compare/selects; swap); emit ceil(K/X) x X vectors",
                "ideal (section 8): N read; URS N + N-1 (FPS NPOINT x 2 x ceil(N/X)); per group ceil(N/X) + sum_k ceil((N-k)/X) "
                "(insertion sort: none) + K; at latency.ii, latency.depth once a frame"};
    }

    KernelLoops kernel_loops(const graph::StageNode& n) const override {
        const auto& c = std::get<kernels::GrouperConfig>(n.config);
        const bool urs_selection = c.sampling == kernels::Sampling::URS && c.sort == kernels::KnnSort::Selection;
        return urs_selection ? grouper_urs(c) : section8(c);
    }

protected:
    FrameSchedule frame(const graph::StageNode& n, const LoopSchedule& s, bool ideal) const override {
        const auto& c = std::get<kernels::GrouperConfig>(n.config);
        const std::uint64_t N = (std::uint64_t)c.N, G = (std::uint64_t)c.G, K = (std::uint64_t)c.S;
        auto cyc = [&](const std::string& l) {
            for (const auto& t : s.loops)
                if (t.name == l) return ideal ? t.cycles_ideal : t.cycles;
            return std::uint64_t(0);  // a loop HLS removed (trip count 1): its cycles are its parent's
        };
        FrameSchedule f;
        Phase read{1, {}};
        spread(read.body, N, cyc("read"), {1, 1}, {});
        f.phases.push_back(read);
        Step sample;
        sample.cycles = cyc("init") + cyc("shuffle") + cyc("sample");
        f.phases.push_back(Phase{1, {sample}});
        if (G > 0) {
            const std::uint64_t group = cyc("group") / G, emit = cyc("emit") / G;
            Phase ph{G, {}};
            Step center;
            center.cycles = group - std::min(group, emit);
            center.writes[0] = 1;
            ph.body.push_back(center);
            spread(ph.body, K, std::min(group, emit), {}, {0, 1});
            f.phases.push_back(ph);
        }
        if (!urs_selection(c))
            f.notes.push_back(std::string(c.sampling == kernels::Sampling::FPS ? "grouper_fps" : "insertion-sort grouper") +
                              ": as-written loops not modelled; section 8's loops, each pipelined at II 1");
        return f;
    }

private:
    static bool urs_selection(const kernels::GrouperConfig& c) {
        return c.sampling == kernels::Sampling::URS && c.sort == kernels::KnnSort::Selection;
    }

    static KernelLoops grouper_urs(const kernels::GrouperConfig& c) {
        const std::uint64_t N = (std::uint64_t)c.N, G = (std::uint64_t)c.G, K = (std::uint64_t)c.S,
                            X = (std::uint64_t)c.PEs;
        const std::uint32_t x = (std::uint32_t)X;
        const int idx_mux = log2_ceil(N);  // levels of the N:1 mux a dynamic idx_array read is
        const int acc = c.distance.format.width;
        KernelLoops k;
        k.function = "grouper_urs";
        k.arrays = {{"pts", Partition::Cyclic, X},          {"emb_buf", Partition::Cyclic, X},
                    {"idx_array", Partition::Complete, 1}, {"sampled_idx", Partition::None, 1},
                    {"dists", Partition::Block, X, "ARRAY_PARTITION variable=dists cyclic factor=PEs (the X accesses in X banks)"},
                    {"idxs", Partition::Block, X, "ARRAY_PARTITION variable=idxs cyclic factor=PEs"}};
        k.arrays[3].remedy = "ARRAY_PARTITION variable=sampled_idx cyclic factor=PEs";

        LoopSpec read = loop_spec("read", "Loop 1", 311, "urs.hpp:311 for (i < N) UNROLL factor=PEs: pts[i] = in_strm.read(); emb_buf[i] = emb_strm.read()",
                             {ceil_div(N, X)}, {N});
        read.streams = {{"in_strm", x}, {"emb_strm", x}};
        read.writes = {{"pts", x}, {"emb_buf", x}};

        LoopSpec init = loop_spec("init", "Loop 2", 319, "urs.hpp:319 for (i < N) UNROLL factor=PEs: idx_array[i] = i", {ceil_div(N, X)}, {N});
        init.writes = {{"idx_array", x}};
        init.body = {{"compare", 16}};  // the register write's index decode

        // The X copies' divisors depend only on the LFSR (one divider latency, in parallel);
        // their swaps depend on each other through idx_array: X (add, N:1 mux) in series.
        LoopSpec shuffle = loop_spec("shuffle", "Loop 3", 325,
                                "urs.hpp:325 for (i < N-1) UNROLL factor=PEs: rand = seed % (N-i); swap idx_array[i], idx_array[i+rand]",
                                {ceil_div(N - 1, X)}, {N - 1});
        shuffle.reads = {{"idx_array", 2 * x, Index::Dynamic}};
        shuffle.writes = {{"idx_array", 2 * x, Index::Dynamic}};
        shuffle.body = {{"urem", 16}, {"add", 16, x}, {"mux_level", 16, (std::uint32_t)(idx_mux * (int)x)}};
        shuffle.recurrence = {{"add", 16, x}, {"mux_level", 16, (std::uint32_t)(idx_mux * (int)x)}};

        LoopSpec sample = loop_spec("sample", "Loop 4", 335, "urs.hpp:335 for (i < G) UNROLL factor=PEs: sampled_idx[i] = idx_array[i]",
                               {ceil_div(G, X)}, {0});
        sample.reads = {{"idx_array", x, Index::Dynamic}};
        sample.writes = {{"sampled_idx", x}};
        sample.body = {{"mux_level", 16, (std::uint32_t)idx_mux}};

        LoopSpec dist = loop_spec("dist", "Loop 5.1", 349,
                             "urs.hpp:349 for (i < N) UNROLL factor=PEs: dists[i] = dx*dx + dy*dy + dz*dz; idxs[i] = i",
                             {ceil_div(N, X)}, {ceil_div(N, X)});
        dist.reads = {{"pts", x}};
        dist.writes = {{"dists", x}, {"idxs", x}};
        dist.body = {{"add", acc}, {"mul_dsp", acc}, {"add", 2 * acc, 2}};

        std::vector<std::uint64_t> scan_trips;
        for (std::uint64_t kk = 0; kk < K; ++kk) scan_trips.push_back(ceil_div(N - std::min(N, kk), X));
        LoopSpec scan = loop_spec("scan", "Loop 5.2.1", 361,
                             "urs.hpp:361 for (i = k; i < N) UNROLL factor=PEs: if (dists[i] < best) best = dists[i], bidx = i",
                             scan_trips, scan_trips);
        scan.reads = {{"dists", x}};
        scan.body = {{"compare", acc, x}, {"select", acc, x}};
        scan.recurrence = scan.body;

        LoopSpec select = loop_spec("select", "Loop 5.2", 358, "urs.hpp:358 for (k < S) { scan; swap dists/idxs [k] and [bidx] }", {K}, {0});
        select.reads = {{"dists", 2, Index::Dynamic}, {"idxs", 2, Index::Dynamic}};
        select.writes = {{"dists", 2, Index::Dynamic}, {"idxs", 2, Index::Dynamic}};
        select.children = {scan};

        // X neighbour indices from one idxs bank, then their features from emb_buf (a
        // dependent read, any bank), then X stream writes.
        LoopSpec emit = loop_spec("emit", "Loop 5.3", 379,
                             "urs.hpp:379 for (k < S) UNROLL factor=PEs: new_pts_strm.write([emb_buf[idxs[k]], center_emb])",
                             {ceil_div(K, X)}, {K});
        emit.reads = {{"idxs", x}, {"emb_buf", x, Index::Dynamic}};
        emit.streams = {{"new_pts_strm", x}};
        emit.body = {{"mem_read", 32}, {"mux_level", 32, (std::uint32_t)log2_ceil(X)}};

        LoopSpec group = loop_spec("group", "Loop 5", 340,
                              "urs.hpp:340 for (s < G) { center = pts[sampled_idx[s]]; dist; select; new_xyz_strm.write(center); emit }",
                              {G}, {0});
        group.reads = {{"sampled_idx", 1, Index::Dynamic}, {"pts", 1, Index::Dynamic}, {"emb_buf", 1, Index::Dynamic}};
        group.streams = {{"new_xyz_strm", 1}};
        group.body = {{"mem_read", 32}, {"mux_level", 32, (std::uint32_t)log2_ceil(X)}};
        group.children = {dist, select, emit};

        k.loops = {read, init, shuffle, sample, group};
        return k;
    }

    // Section 8's loops as the only description (variants without a modelled library loop
    // nest): each a pipelined loop of its section-8 iterations.
    static KernelLoops section8(const kernels::GrouperConfig& c) {
        const std::uint64_t N = (std::uint64_t)c.N, G = (std::uint64_t)c.G, K = (std::uint64_t)c.S,
                            X = (std::uint64_t)c.PEs;
        KernelLoops k;
        k.function = c.sampling == kernels::Sampling::FPS ? "grouper_fps (section 8 loops)" : "grouper, insertion sort (section 8 loops)";
        auto piped = [](LoopSpec l) {
            l.pipeline_pragma = true;
            return l;
        };
        const std::uint64_t sampling = c.sampling == kernels::Sampling::URS ? N + (N - 1) : G * 2 * ceil_div(N, X);
        std::uint64_t select = 0;
        if (c.sort == kernels::KnnSort::Selection)
            for (std::uint64_t kk = 0; kk < K; ++kk) select += ceil_div(N - std::min(N, kk), X);
        LoopSpec read = piped(loop_spec("read", "Loop 1", 0, "section 8: N points, one a cycle", {N}, {N}));
        read.streams = {{"in_strm", 1}, {"emb_strm", 1}};
        LoopSpec init = piped(loop_spec("init", "Loop 2", 0, "section 8: sampling", {sampling}, {sampling}));
        LoopSpec dist = piped(loop_spec("dist", "Loop 3.1", 0, "section 8: ceil(N/X) distance cycles", {ceil_div(N, X) + select},
                                   {ceil_div(N, X) + select}));
        LoopSpec emit = piped(loop_spec("emit", "Loop 3.2", 0, "section 8: K vectors, one a cycle", {K}, {K}));
        emit.streams = {{"new_pts_strm", 1}};
        LoopSpec group = loop_spec("group", "Loop 3", 0, "section 8: per group", {G}, {0});
        group.children = {dist, emit};
        k.loops = {read, init, group};
        return k;
    }
};
}  // namespace
std::unique_ptr<LatencyModel> make_grouper_latency() { return std::make_unique<GrouperLatency>(); }
}  // namespace hls4pc::timing
