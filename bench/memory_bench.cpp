// Peak memory of long runs, against the bounds docs/robustness.md ("Memory") documents:
//  - an accuracy run over 10,000 clouds (the fixed-point run alone, and with the float
//    reference and two SystemC frames beside it): at most kBaseMiB + kPerCloudKiB a cloud;
//  - run --dump-dir over 8 frames: at most kDumpGrowthMiB above the same run of 1 frame.
// Each case is the CLI as a user runs it (a child process; its peak resident set from
// wait4), on a procedural data set of 10,000 clouds of 1,024 points made first (~110 MB
// in a temporary directory, removed after). Prints a table; exits 1 if a bound is passed.
// Run: bench/run build memory (or build/bench/bench-memory). About 4 minutes on 2 cores.
#include <unistd.h>

#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <string>
#include <vector>

#include "../tests/support/child_process.hpp"

extern "C" int sc_main(int, char**) { return 0; }

namespace {

// The documented bounds (docs/robustness.md, "Memory"): measured, with headroom, on the
// machine the doc names; a change that needs more must change the doc too.
constexpr double kBaseMiB = 160;       // the loaded model, weights, kernels' scratch
constexpr double kPerCloudKiB = 48;    // a cloud's points, its scores and counters
constexpr double kDumpGrowthMiB = 64;  // 8 dumped frames over 1 (holding them: 118 MiB a frame)

struct Peak {
    int exit_code = -1;
    double mib = 0, seconds = 0;
};

Peak run(const std::vector<std::string>& args) {
    std::vector<std::string> all{HLS4PC_CLI};
    all.insert(all.end(), args.begin(), args.end());
    const auto t0 = std::chrono::steady_clock::now();
    const testsupport::ChildPeak c = testsupport::wait_child_peak(testsupport::spawn_child(all, "/dev/null"));
    Peak p;
    p.exit_code = c.waited ? c.exit_code : -1;
    p.mib = (double)c.peak_rss_kib / 1024.0;
    p.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    return p;
}

bool row(const char* what, const Peak& p, double bound_mib) {
    const bool ok = p.exit_code == 0 && p.mib <= bound_mib;
    std::printf("  %-52s %8.1f MiB  bound %7.1f MiB  %6.1f s  %s\n", what, p.mib, bound_mib, p.seconds,
                p.exit_code != 0 ? "FAILED TO RUN" : ok ? "within" : "ABOVE THE BOUND");
    return ok;
}

}  // namespace

int main() {
    namespace fs = std::filesystem;
    const fs::path dir = fs::temp_directory_path() / ("hls4pc-bench-memory." + std::to_string(getpid()));
    fs::create_directories(dir);
    const std::string data = (dir / "data").string();
    bool ok = true;
    std::printf("peak resident set of whole CLI runs (%s)\n", HLS4PC_CLI);
    const Peak made = run({"make-dataset", "--out", data, "--per-class", "1", "--test-per-class", "250", "--points",
                           "1024", "--compress", "1"});
    if (made.exit_code != 0) {
        std::printf("make-dataset failed (exit %d)\n", made.exit_code);
        fs::remove_all(dir);
        return 1;
    }
    for (int clouds : {1000, 10000}) {
        const std::string what = "run --functional, " + std::to_string(clouds) + " clouds";
        ok &= row(what.c_str(), run({"run", "--functional", "--data", data, "--limit", std::to_string(clouds)}),
                  kBaseMiB + kPerCloudKiB * clouds / 1024.0);
    }
    ok &= row("run (float beside, 2 SystemC frames), 10000 clouds",
              run({"run", "--data", data, "--limit", "10000", "--frames", "2", "--no-fifo-search"}),
              kBaseMiB + kPerCloudKiB * 10000 / 1024.0);
    const Peak one = run({"run", "--frames", "1", "--limit", "1", "--no-fifo-search", "--no-float", "--dump-dir",
                          (dir / "dump1").string()});
    ok &= row("run --dump-dir, 1 frame", one, one.mib);
    ok &= row("run --dump-dir, 8 frames", run({"run", "--frames", "8", "--limit", "8", "--no-fifo-search", "--no-float",
                                                "--dump-dir", (dir / "dump8").string()}),
              one.mib + kDumpGrowthMiB);
    fs::remove_all(dir);
    std::printf("%s\n", ok ? "all within their bounds" : "a bound was passed (docs/robustness.md, \"Memory\")");
    return ok ? 0 : 1;
}
