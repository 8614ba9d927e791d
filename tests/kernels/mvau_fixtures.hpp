// What the MVAU tests hand the golden model: a config's MvauSpec, and the replicated input
// stream the golden MAC reads (pixel, fold, channel) — built here, independently of
// mvau_conv_buffer.
#pragma once

#include <string>
#include <vector>

#include "golden/mvau_golden.hpp"
#include "kernels/mvau.hpp"
#include "kernels/mvau_engine.hpp"

namespace mvau_fixtures {

inline golden::MvauSpec spec_of(const hls4pc::kernels::MvauConfig& c) {
    golden::MvauSpec s;
    s.fc = c.variant == hls4pc::kernels::MvauVariant::Fc;
    s.cin = c.in_channels;
    s.cout = c.out_channels;
    s.pe = c.pe;
    s.simd = c.simd;
    s.input = golden::fmt_of(c.input);
    s.weight = golden::fmt_of(c.weight);
    s.bias = golden::fmt_of(c.bias);
    s.mul = golden::fmt_of(c.mul);
    s.acc = golden::fmt_of(c.acc);
    s.output = golden::fmt_of(c.output);
    return s;
}

inline hls4pc::kernels::Frame replicate(const hls4pc::kernels::Frame& in, int cin, int nf) {
    hls4pc::kernels::Frame r;
    for (std::size_t p = 0; p < in.size() / (std::size_t)cin; ++p)
        for (int f = 0; f < nf; ++f)
            for (int c = 0; c < cin; ++c) r.push_back(in[p * (std::size_t)cin + (std::size_t)c]);
    return r;
}

// An MvauEngine with `opt` against the golden model on `in`: "" when bits and counters agree,
// else the engine's path reason and what differs. *path (when given) gets the engine's path.
inline std::string engine_vs_golden(const hls4pc::kernels::MvauConfig& c, const std::vector<std::int64_t>& m,
                                    const std::vector<std::int64_t>& b, const hls4pc::kernels::Frame& in,
                                    const hls4pc::kernels::MvauEngine::Options& opt,
                                    hls4pc::kernels::MvauEngine::Path* path = nullptr) {
    using namespace hls4pc::kernels;
    const MvauWeights w = mvau_pack_weights(c, m, b);
    MvauEngine e(c, w, opt);
    if (path) *path = e.path();
    Frame got;
    MvauCounters cnt;
    e.run(in, got, &cnt);
    const auto g = golden::mvau(spec_of(c), m, b, replicate(in, c.in_channels, c.neuron_fold()));
    const bool counters = cnt.mul == g.mul && cnt.acc == g.acc && cnt.bias == g.bias && cnt.output == g.output;
    if (got == g.out && counters) return "";
    return e.path_reason() + (got != g.out ? " (bits differ)" : " (counters differ)");
}

// The kernel's operation counters agree with the golden model's.
inline bool same_counters(const hls4pc::kernels::MvauCounters& a, const golden::MvauResult& g) {
    return a.mul == g.mul && a.acc == g.acc && a.bias == g.bias && a.output == g.output;
}

}  // namespace mvau_fixtures
