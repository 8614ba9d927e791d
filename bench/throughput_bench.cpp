// The figures of docs/performance.md, all measured in one run on this machine: the
// bit-exact functional path of the default model (PointMLP-Lite, 512 points, 8/8 bits, the
// weights trained on data/procedural40 and its test clouds) in samples/s on 1 thread and on
// all cores; the timed SystemC frame; `estimate` configs/s; the peak memory a frame; and,
// when python3-torch is installed, PyTorch float32 inference of the same topology
// (bench/pytorch_pointmlp_lite.py, plain PyTorch, random weights; the network as written,
// Conv1d + BatchNorm1d, and with batch-norm folded into Linear layers) with the ratio
// functional(all threads) / PyTorch(best of its forms and thread counts).
//
// Run: bench/run throughput (or build/bench/bench-throughput [--seconds S] [--no-torch]
// [--profile-functional N]).
#include <spdlog/spdlog.h>

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <fstream>
#include <memory>
#include <sstream>
#include <string>
#include <thread>

#include "accuracy/evaluation.hpp"
#include "functional/functional_run.hpp"
#include "graph/builder.hpp"
#include "io/dataset.hpp"
#include "io/weights_file.hpp"
#include "kernels/maxpool.hpp"
#include "kernels/mvau_engine.hpp"
#include "kernels/relu.hpp"
#include "kernels/grouper.hpp"
#include "systemc/fifo_sizing.hpp"
#include "systemc/pipeline_sim.hpp"
#include "timing/estimate.hpp"
#include "util/cpu_isa.hpp"

extern "C" int sc_main(int, char**) { return 0; }

using namespace hls4pc;

namespace {

double now_s() {
    return std::chrono::duration<double>(std::chrono::steady_clock::now().time_since_epoch()).count();
}

// Runs f(batch) repeatedly for about `seconds` (at least once); returns items per second.
template <class F>
double rate(double seconds, std::size_t items_per_call, F&& f) {
    std::size_t items = 0;
    const double t0 = now_s();
    double t = t0;
    do {
        f();
        items += items_per_call;
        t = now_s();
    } while (t - t0 < seconds);
    return (double)items / (t - t0);
}

long status_kib(const char* key) {
    std::ifstream in("/proc/self/status");
    std::string line;
    const std::size_t n = std::strlen(key);
    while (std::getline(in, line))
        if (line.compare(0, n, key) == 0) return std::atol(line.c_str() + n + 1);
    return -1;
}

// Resets the peak RSS (VmHWM) to the current RSS (Linux >= 4.0); false if refused.
bool reset_peak_rss() {
    std::ofstream f("/proc/self/clear_refs");
    if (!f) return false;
    f << "5";
    return (bool)f.flush();
}

std::string run_torch(const std::string& script, double seconds, int threads) {
    std::ostringstream cmd;
    // With the simulator capped to AVX2 (HLS4PC_MAX_CPU_ISA=avx2, an AVX2-only CPU's path),
    // torch is capped alike (oneDNN and OpenBLAS), so that the ratio compares like with like.
    const char* cap = std::getenv("HLS4PC_MAX_CPU_ISA");
    if (cap && std::string(cap) == "avx2") cmd << "ONEDNN_MAX_CPU_ISA=AVX2 DNNL_MAX_CPU_ISA=AVX2 OPENBLAS_CORETYPE=Haswell ";
    cmd << "GLIBC_TUNABLES=glibc.malloc.mmap_max=0:glibc.malloc.trim_threshold=68719476736 /usr/bin/python3 "
        << script << " --threads 1," << threads << " --seconds " << seconds << " 2>&1";
    std::string out;
    if (FILE* p = popen(cmd.str().c_str(), "r")) {
        char buf[512];
        while (fgets(buf, sizeof buf, p)) out += buf;
        pclose(p);
    }
    return out;
}

}  // namespace

int main(int argc, char** argv) {
    double seconds = 4.0;
    bool torch = true;
    int profile_frames = 0, profile_systemc = 0;
    bool list_stages = false;
    for (int i = 1; i < argc; ++i) {
        const std::string a = argv[i];
        if (a == "--seconds" && i + 1 < argc) seconds = std::atof(argv[++i]);
        else if (a == "--no-torch") torch = false;
        else if (a == "--list-stages") list_stages = true;
        else if (a == "--profile-systemc" && i + 1 < argc) profile_systemc = std::atoi(argv[++i]);
        else if (a == "--profile-functional" && i + 1 < argc) profile_frames = std::atoi(argv[++i]);
        else {
            std::fprintf(stderr, "usage: bench-throughput [--seconds S] [--no-torch] [--profile-functional N] [--profile-systemc N] [--list-stages]\n");
            return 2;
        }
    }
    spdlog::set_level(spdlog::level::warn);
    const std::string src = HLS4PC_SOURCE_DIR;
    const int cores = (int)std::max(1u, std::thread::hardware_concurrency());

    const auto hw = graph::load_hw_spec(graph::default_hw_path());
    const auto model = graph::load_model_spec(hw.model);
    const auto wf = io::load_weights_file(src + "/data/procedural40/pointmlp_lite_w8a8.h5");
    graph::BuildOptions bo;
    bo.weights_file = &wf;
    const auto g = graph::build_graph(model, hw, bo);
    io::DatasetOptions dopt;
    dopt.points = g.points;
    dopt.limit = 64;
    const auto data = io::load_dataset(src + "/data/procedural40", dopt);
    std::uint64_t ignored = 0;
    const auto clouds = accuracy::quantize_clouds(data.clouds, g.point_format, &ignored);

    if (list_stages) {  // which method and formats each stage gets
        for (const auto& s : g.stages) {
            std::printf("%-22s %-12s", s.name.c_str(), s.kind().c_str());
            if (const auto* c = std::get_if<kernels::MvauConfig>(&s.config)) {
                kernels::MvauEngine e(*c, *s.weights);
                std::printf(" %dx%d in %s w %s mul %s acc %s out %s: %s", c->in_channels, c->out_channels,
                            c->input.str().c_str(), c->weight.str().c_str(), c->mul.str().c_str(),
                            c->acc.str().c_str(), c->output.str().c_str(), e.path_reason().c_str());
            } else if (const auto* r = std::get_if<kernels::ReluConfig>(&s.config)) {
                std::printf(" in %s out %s", r->input.str().c_str(), r->output.str().c_str());
            } else if (const auto* m = std::get_if<kernels::MaxPoolConfig>(&s.config)) {
                std::printf(" in %s out %s window %d", m->input.str().c_str(), m->output.str().c_str(), m->window);
            } else if (const auto* gr = std::get_if<kernels::GrouperConfig>(&s.config)) {
                std::printf(" N %d G %d S %d D %d feature %s", gr->N, gr->G, gr->S, gr->D, gr->feature.str().c_str());
            }
            std::printf("\n");
        }
        return 0;
    }
    if (profile_systemc > 0) {  // for perf record: N one-frame timed SystemC runs
        const auto depths = systemc::resolve_depths(g);
        std::vector<kernels::Frame> one(clouds.begin(), clouds.begin() + 1);
        for (int i = 0; i < profile_systemc; ++i) {
            systemc::SimOptions o;
            o.frames = 1;
            o.clouds = &one;
            (void)systemc::simulate(g, depths, o);
        }
        return 0;
    }
    if (profile_frames > 0) {  // for perf record: the functional path alone, one thread
        functional::FunctionalPipeline fp(g);
        for (int i = 0; i < profile_frames; ++i) fp.run_frame(clouds[(std::size_t)i % clouds.size()]);
        return 0;
    }

    std::printf("default model: %s on %s, %zu stages, %.2f M MAC/frame, weights %s\n", model.name.c_str(),
                hw.name.c_str(), g.stages.size(), g.macs_per_frame() / 1e6, g.weights_source.c_str());
    {
        std::size_t by_path[5] = {0, 0, 0, 0, 0};
        for (const auto& s : g.stages)
            if (const auto* c = std::get_if<kernels::MvauConfig>(&s.config))
                ++by_path[(int)kernels::MvauEngine(*c, *s.weights).path()];
        std::printf("  %s\n", util::cpu_summary().c_str());
        std::printf("  MVAU methods: %zu reference loop, %zu float GEMM, %zu double GEMM, %zu int8 VNNI GEMM, %zu int16 AVX2 GEMM\n",
                    by_path[0], by_path[1], by_path[2], by_path[3], by_path[4]);
    }

    // Peak memory of one frame: the RSS high-water mark while a warm pipeline runs a frame,
    // over the RSS before it (the graph, the weights and the data are loaded already).
    functional::FunctionalPipeline fp(g);
    std::printf("  functional fusion: %zu MVAU chains, %zu narrow hand-offs, %zu with their max-pool\n",
                fp.fused_chains(), fp.narrow_handoffs(), fp.pooled_chains());
    fp.run_frame(clouds[0]);
    long peak_kib = -1, base_kib = status_kib("VmRSS:");
    if (reset_peak_rss()) {
        fp.run_frame(clouds[1]);
        peak_kib = status_kib("VmHWM:") - base_kib;
    }

    // Functional, bit-exact: whole frames, 1 thread and all cores (run_functional, the
    // accuracy runs' path). Each call builds its threads' pipelines (about 20 ms each: the
    // MVAU engines plan their paths from the weights), which a user's run does once for the
    // whole data set: the 64 clouds a call keep that under a tenth of the time.
    std::vector<kernels::Frame> batch(clouds.begin(), clouds.begin() + std::min<std::size_t>(clouds.size(), 64));
    const double sps1 = rate(seconds, batch.size(), [&] { functional::run_functional(g, batch, 1); });
    const double spsN = rate(seconds, batch.size(), [&] { functional::run_functional(g, batch, cores); });

    // SystemC, timed + bit-exact, one frame a simulation (one core).
    const auto depths = systemc::resolve_depths(g);
    std::vector<kernels::Frame> one(clouds.begin(), clouds.begin() + 1);
    double t_sc = 1e30;
    std::uint64_t cpf = 0;
    for (int i = 0; i < 3; ++i) {
        systemc::SimOptions o;
        o.frames = 1;
        o.clouds = &one;
        const double t0 = now_s();
        const auto r = systemc::simulate(g, depths, o);
        t_sc = std::min(t_sc, now_s() - t0);
        cpf = r.end_cycle;
        if (!r.completed) std::printf("SYSTEMC NOT COMPLETED: %s\n", r.diagnosis.c_str());
    }
    // The same with 4 frames in one simulation: the cost of a frame once the simulation is
    // built (modules, FIFOs, kernels) and the pipeline overlaps frames, as in a long run.
    double t_sc4 = 1e30;
    {
        std::vector<kernels::Frame> four(clouds.begin(), clouds.begin() + 4);
        for (int i = 0; i < 2; ++i) {
            systemc::SimOptions o;
            o.frames = 4;
            o.clouds = &four;
            const double t0 = now_s();
            const auto r = systemc::simulate(g, depths, o);
            t_sc4 = std::min(t_sc4, now_s() - t0);
            if (!r.completed) std::printf("SYSTEMC NOT COMPLETED: %s\n", r.diagnosis.c_str());
        }
    }
    const double est = rate(std::min(seconds, 1.0), 1, [&] { (void)timing::estimate(g); });

    std::printf("  functional bit-exact, 1 thread        %8.1f samples/s  (%.1f ms a frame, %.1f GMAC/s)\n", sps1,
                1e3 / sps1, sps1 * g.macs_per_frame() / 1e9);
    std::printf("  functional bit-exact, %d threads       %8.1f samples/s\n", cores, spsN);
    std::printf("  SystemC timed + bit-exact, 1 frame    %8.3f s a frame  (%.1f frames/s, %llu cycles)\n", t_sc,
                1 / t_sc, (unsigned long long)cpf);
    std::printf("  SystemC timed + bit-exact, 4 frames   %8.3f s a frame  (one simulation; %.3f s a frame after the\n"
                "                                                          first: the simulation's set-up is %.3f s)\n",
                t_sc4 / 4, (t_sc4 - t_sc) / 3, std::max(0.0, t_sc - (t_sc4 - t_sc) / 3));
    std::printf("  estimate                              %8.0f configs/s\n", est);
    if (peak_kib >= 0) std::printf("  peak memory of a frame (functional)   %8.1f MiB over the loaded pipeline\n", peak_kib / 1024.0);

    if (!torch) return 0;
    const std::string out = run_torch(src + "/bench/pytorch_pointmlp_lite.py", seconds, cores);
    double best = 0;
    std::string best_pair;  // "form=F threads=T" of the fastest measurement, for the ratio lines
    std::string blas;  // the BLAS torch runs on: "openblas", "reference", ... (blas_probe.py)
    std::istringstream lines(out);
    std::string line;
    // The value of key=VALUE in a torch line ("" without it).
    const auto field = [](const std::string& l, const std::string& key) {
        const auto at = l.find(" " + key + "=");
        if (at == std::string::npos) return std::string();
        const auto from = at + key.size() + 2;
        return l.substr(from, l.find(' ', from) - from);
    };
    while (std::getline(lines, line)) {
        if (line.find("not-installed") != std::string::npos) {
            std::printf("  PyTorch: python3-torch not installed, no ratio\n");
            return 0;
        }
        if (line.rfind("pytorch blas=", 0) == 0) blas = line.substr(13, line.find(' ', 13) - 13);
        const auto k = line.find("samples_per_s=");
        if (line.rfind("pytorch form=", 0) == 0 && k != std::string::npos) {
            // Every form and thread count is a baseline a user could pick: the ratio takes the
            // fastest, whichever it is.
            const double sps = std::atof(line.c_str() + k + 14);
            if (sps > best) {
                best = sps;
                best_pair = "form=" + field(line, "form") + " threads=" + field(line, "threads");
            }
            std::printf("  PyTorch float32: %s\n", line.substr(8).c_str());
        } else if (line.rfind("pytorch best ", 0) == 0) {
            std::printf("  PyTorch float32 best: %s\n", line.substr(13).c_str());
        } else if (!line.empty()) {
            std::printf("  PyTorch: %s\n", line.c_str());
        }
    }
    if (best > 0 && (blas == "reference" || blas == "unknown" || blas.empty())) {
        // A ratio against the netlib BLAS would be ~25x too good (issue 18): refuse it.
        std::printf("  no ratio: PyTorch runs on the %s BLAS, not a fast one; install Debian's "
                    "libopenblas0-pthread (docs/performance.md) and run again\n",
                    blas.empty() ? "an unidentified" : blas.c_str());
    } else if (best > 0) {
        std::printf("  ratio functional(%d threads) / PyTorch(best: %s) = %.2f  (target >= 3)\n", cores,
                    best_pair.c_str(), spsN / best);
        std::printf("  ratio functional(best of 1, %d threads) / PyTorch(best: %s) = %.2f\n", cores,
                    best_pair.c_str(), std::max(sps1, spsN) / best);
    }
    return 0;
}
