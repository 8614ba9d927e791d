// MvauEngine against mvau_layer on a 256 -> 256 pointwise conv with the default 8-bit
// pipeline formats (the engine's float GEMM path): GMAC/s on 1024 pixels per call, and the
// per-call time of 1-pixel runs, which is how the pipeline calls it. Checks that both give
// the same bits and counters. Takes a few seconds.
#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <random>
#include <vector>

#include "kernels/mvau.hpp"
#include "kernels/mvau_engine.hpp"

// libsystemc is linked with the library (its timed pipeline) and references sc_main.
extern "C" int sc_main(int, char**) { return 0; }

using namespace hls4pc;
using namespace hls4pc::kernels;
using Clock = std::chrono::steady_clock;

namespace {

double seconds_since(Clock::time_point t0) { return std::chrono::duration<double>(Clock::now() - t0).count(); }

std::vector<std::int64_t> random_raws(std::mt19937_64& rng, const fx::Format& f, std::size_t n) {
    std::uniform_int_distribution<std::int64_t> d(f.min_raw(), f.max_raw());
    std::vector<std::int64_t> v(n);
    for (auto& x : v) x = d(rng);
    return v;
}

bool same(const MvauCounters& a, const MvauCounters& b) {
    return a.mul == b.mul && a.acc == b.acc && a.bias == b.bias && a.output == b.output;
}

// Runs f repeatedly for at least min_s seconds (and at least min_reps times); returns the
// best time of one call.
template <class F>
double best_time(F&& f, double min_s, int min_reps) {
    double best = 1e30;
    const auto start = Clock::now();
    for (int r = 0; r < min_reps || seconds_since(start) < min_s; ++r) {
        const auto t0 = Clock::now();
        f();
        best = std::min(best, seconds_since(t0));
    }
    return best;
}

}  // namespace

int main() {
    const int C = 256, pixels = 1024;
    MvauConfig cfg = MvauConfig::conv(C, C, 16, 16);
    cfg.input = cfg.weight = cfg.bias = cfg.output = library_format(8, 1);
    cfg.mul = library_format(16, 2);
    cfg.acc = library_format(32, 18);
    std::mt19937_64 rng(1);
    const MvauWeights w =
        mvau_pack_weights(cfg, random_raws(rng, cfg.weight, (std::size_t)C * C), random_raws(rng, cfg.bias, C));
    const Frame in = random_raws(rng, cfg.input, (std::size_t)pixels * C);
    const double macs = (double)pixels * C * C;

    MvauEngine engine(cfg, w);
    std::printf("mvau 256->256, %d pixels, %s\n  path: %s\n", pixels, cfg.acc.str().c_str(),
                engine.path_reason().c_str());

    // The reference (slow: best of two calls); it gives the expected bits.
    MvauCounters ref_cnt;
    Frame ref;
    const double t_ref = best_time([&] { ref = mvau_layer(cfg, w, in, &ref_cnt); }, 0.0, 2);

    Frame out;
    MvauCounters cnt;
    engine.run(in, out, &cnt);  // warm-up (scratch buffers), and the check
    if (out != ref || !same(cnt, ref_cnt)) {
        std::printf("MISMATCH: the engine differs from mvau_layer\n");
        return 1;
    }
    const double t_eng = best_time([&] { engine.run(in, out, nullptr); }, 1.0, 5);

    std::printf("  mvau_layer   : %10.3f ms/call  %8.3f GMAC/s\n", t_ref * 1e3, macs / t_ref * 1e-9);
    std::printf("  MvauEngine   : %10.3f ms/call  %8.3f GMAC/s  (%.0fx)\n", t_eng * 1e3, macs / t_eng * 1e-9,
                t_ref / t_eng);

    // 1-pixel calls, as the pipeline makes them: mean over a sweep of all pixels.
    Frame one;
    MvauCounters one_cnt;
    Frame gathered((std::size_t)pixels * C);
    for (int p = 0; p < pixels; ++p) {  // warm-up and check
        engine.run(in.data() + (std::size_t)p * C, 1, one, &one_cnt);
        std::copy(one.begin(), one.end(), gathered.begin() + (std::size_t)p * C);
    }
    if (gathered != ref || !same(one_cnt, ref_cnt)) {
        std::printf("MISMATCH: 1-pixel engine runs differ from mvau_layer\n");
        return 1;
    }
    const double t_sweep = best_time(
        [&] {
            for (int p = 0; p < pixels; ++p) engine.run(in.data() + (std::size_t)p * C, 1, one, &one_cnt);
        },
        1.0, 3);
    const double t_one = t_sweep / pixels;
    std::printf("  engine 1 pixel: %9.3f us/call  %8.3f GMAC/s\n", t_one * 1e6, (double)C * C / t_one * 1e-9);
    // The reference per pixel, for scale (Frame in/out like the pipeline would).
    const Frame pixel(in.begin(), in.begin() + C);
    const double t_ref_one = best_time([&] { (void)mvau_layer(cfg, w, pixel); }, 0.3, 3);
    std::printf("  layer 1 pixel : %9.3f us/call  %8.3f GMAC/s\n", t_ref_one * 1e6, (double)C * C / t_ref_one * 1e-9);
    return 0;
}
