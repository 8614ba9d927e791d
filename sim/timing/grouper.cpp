// Grouper (spec section 8): N cycles reading points and features; sampling (URS: N index
// init + N-1 shuffle steps; FPS: per sample one distance update and one argmax pass, each
// ceil(N/X)); then per group: the center's xyz after ceil(N/X) distance cycles plus the
// selection (selection sort: sum over k of ceil((N-k)/X); insertion sort: none beyond the
// distance pass), then K neighbour vectors, one a cycle. All loops at the configured II.
#include "timing/models.hpp"

namespace hls4pc::timing {
namespace {
class GrouperLatency final : public LatencyModel {
public:
    std::vector<std::string> loops() const override {
        return {"read loop: N trips (a point and its feature vector a cycle), II latency.ii",
                "sampling: URS N index inits + N-1 shuffle steps; FPS NPOINT x 2 x ceil(N/X) (distance update, argmax)",
                "group loop: NPOINT trips: center distances ceil(N/X) + selection sum_k ceil((N-k)/X) (insertion sort: none), then K neighbour vectors, one a cycle",
                "pipeline depth (latency.depth) once a frame"};
    }
    FrameSchedule schedule(const graph::StageNode& n) const override {
        const auto& c = std::get<kernels::GrouperConfig>(n.config);
        const std::uint64_t N = (std::uint64_t)c.N, X = (std::uint64_t)c.PEs, K = (std::uint64_t)c.S;
        const std::uint64_t ii = effective_ii(n.latency, 1);
        FrameSchedule f;
        Step read;
        read.count = N;
        read.cycles = ii;
        read.reads = {1, 1};
        f.phases.push_back(Phase{1, {read}});
        Step sample;
        sample.cycles = ii * (c.sampling == kernels::Sampling::URS ? N + (N - 1)
                                                                   : (std::uint64_t)c.G * 2 * ceil_div(N, X));
        f.phases.push_back(Phase{1, {sample}});
        std::uint64_t select = 0;
        if (c.sort == kernels::KnnSort::Selection)
            for (std::uint64_t k = 0; k < K; ++k) select += ceil_div(N - k, X);
        Step center;
        center.cycles = ii * (ceil_div(N, X) + select);
        center.writes[0] = 1;
        Step emit;
        emit.count = K;
        emit.cycles = ii;
        emit.writes[1] = 1;
        f.phases.push_back(Phase{(std::uint64_t)c.G, {center, emit}});
        f.fill_cycles = (std::uint64_t)n.latency.depth;
        return f;
    }
};
}  // namespace
std::unique_ptr<LatencyModel> make_grouper_latency() { return std::make_unique<GrouperLatency>(); }
}  // namespace hls4pc::timing
