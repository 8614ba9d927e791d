// Ctrl-C and SIGTERM (issue 19, item 6): the CLI is started as a child, signalled once its
// staging path exists, and must say "interrupted", die of the signal and leave no
// "D.partial.<pid>/" (run --dump-dir) or "D.tmp.<pid>/" with its partial .h5 (make-dataset).
#include <catch2/catch.hpp>

#include <chrono>
#include <csignal>
#include <fcntl.h>
#include <filesystem>
#include <spawn.h>
#include <sys/wait.h>
#include <thread>
#include <unistd.h>
#include <vector>

#include "support/paths.hpp"
#include "support/run_cli.hpp"
#include "support/scratch.hpp"
#include "support/spawn_cli.hpp"
#include "util/interrupt_cleanup.hpp"

using Catch::Contains;
namespace fs = std::filesystem;
using testsupport::leftovers;
using testsupport::spawn_cli;

namespace {

// Polls `ready` for up to 60 s; false when the child ended first or time ran out.
template <class F>
bool wait_until(pid_t pid, F ready) {
    const auto until = std::chrono::steady_clock::now() + std::chrono::seconds(60);
    while (std::chrono::steady_clock::now() < until) {
        if (ready()) return true;
        int st;
        if (waitpid(pid, &st, WNOHANG) == pid) return false;
        std::this_thread::sleep_for(std::chrono::milliseconds(5));
    }
    return false;
}

int reap(pid_t pid) {
    const auto until = std::chrono::steady_clock::now() + std::chrono::seconds(30);
    int st = 0;
    while (waitpid(pid, &st, WNOHANG) == 0) {
        if (std::chrono::steady_clock::now() > until) {
            kill(pid, SIGKILL);
            waitpid(pid, &st, 0);
            FAIL("the child did not end within 30 s of the signal");
        }
        std::this_thread::sleep_for(std::chrono::milliseconds(5));
    }
    return st;
}

void expect_interrupted(int status, int sig, const std::string& err_file) {
    INFO("stderr: " << testsupport::slurp(err_file));
    REQUIRE(WIFSIGNALED(status));
    CHECK(WTERMSIG(status) == sig);
    CHECK_THAT(testsupport::slurp(err_file), Contains("hls4pc-sim: interrupted"));
}

}  // namespace

TEST_CASE("run --dump-dir interrupted by SIGINT or SIGTERM removes D.partial.<pid>", "[cli][interrupt]") {
    const int sig = GENERATE(SIGINT, SIGTERM);
    testsupport::ScratchDir dir("interrupt-run");
    const std::string dumps = dir.file("dumps"), err = dir.file("err.txt");
    const pid_t pid = spawn_cli({"run", "--synthetic", "--frames", "4000", "--no-fifo-search", "--dump-dir", dumps}, err);
    const fs::path staging = dumps + ".partial." + std::to_string(pid);
    REQUIRE(wait_until(pid, [&] { return fs::exists(staging); }));
    std::this_thread::sleep_for(std::chrono::milliseconds(300));  // into the SystemC run
    kill(pid, sig);
    expect_interrupted(reap(pid), sig, err);
    CHECK_FALSE(fs::exists(staging));
    CHECK_FALSE(fs::exists(dumps));
    CHECK(leftovers(dir.path).empty());
}

TEST_CASE("an interrupted run leaves the previous --dump-dir as it was", "[cli][interrupt]") {
    testsupport::ScratchDir dir("interrupt-rerun");
    const std::string dumps = dir.file("dumps"), err = dir.file("err.txt");
    const auto first = testsupport::run_cli("run --synthetic --frames 1 --no-fifo-search --dump-dir " + dumps);
    REQUIRE(first.exit_code == 0);
    REQUIRE(fs::exists(fs::path(dumps) / "manifest.json"));
    const pid_t pid = spawn_cli({"run", "--synthetic", "--frames", "4000", "--no-fifo-search", "--dump-dir", dumps}, err);
    REQUIRE(wait_until(pid, [&] { return fs::exists(dumps + ".partial." + std::to_string(pid)); }));
    kill(pid, SIGINT);
    expect_interrupted(reap(pid), SIGINT, err);
    CHECK(fs::exists(fs::path(dumps) / "manifest.json"));
    CHECK(leftovers(dir.path).empty());
}

TEST_CASE("make-dataset interrupted by SIGINT or SIGTERM removes D.tmp.<pid> and its partial .h5",
          "[cli][interrupt]") {
    const int sig = GENERATE(SIGINT, SIGTERM);
    testsupport::ScratchDir dir("interrupt-dataset");
    const std::string out = dir.file("data"), err = dir.file("err.txt");
    const pid_t pid =
        spawn_cli({"make-dataset", "--out", out, "--classes", "40", "--per-class", "2000", "--points", "1024"}, err);
    const fs::path staging = out + ".tmp." + std::to_string(pid);
    // Signalled while the first HDF5 file is being written.
    REQUIRE(wait_until(pid, [&] {
        std::error_code ec;
        return fs::exists(staging / "ply_data_train0.h5", ec) && fs::file_size(staging / "ply_data_train0.h5", ec) > 0;
    }));
    kill(pid, sig);
    expect_interrupted(reap(pid), sig, err);
    CHECK_FALSE(fs::exists(staging));
    CHECK_FALSE(fs::exists(out));
    CHECK(leftovers(dir.path).empty());
}

TEST_CASE("an accuracy run and a long SystemC run end within a second of SIGINT", "[cli][interrupt]") {
    testsupport::ScratchDir dir("interrupt-timing");
    const std::string err = dir.file("err.txt");
    struct LongRun {
        const char* name;
        std::vector<std::string> args;
    };
    // Each is signalled half a second after the graph is built (the log's "N stages" line):
    // the accuracy run is then in its pass over 200 clouds (5 s or more), the SystemC run
    // in its 4000 frames (minutes).
    const std::vector<LongRun> runs = {
        {"accuracy run", {"run", "--data", std::string(HLS4PC_SOURCE_DIR) + "/data/procedural40", "--frames", "1",
                          "--no-fifo-search"}},
        {"SystemC run", {"run", "--synthetic", "--frames", "4000", "--no-fifo-search"}},
    };
    for (const auto& r : runs) {
        INFO(r.name);
        const pid_t pid = spawn_cli(r.args, err);
        REQUIRE(wait_until(pid, [&] { return testsupport::slurp(err).find(" stages, ") != std::string::npos; }));
        std::this_thread::sleep_for(std::chrono::milliseconds(500));
        const auto t0 = std::chrono::steady_clock::now();
        kill(pid, SIGINT);
        const int status = reap(pid);
        const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
        expect_interrupted(status, SIGINT, err);
        INFO("ended " << seconds << " s after the signal");
        CHECK(seconds < 1.0);
    }
}

TEST_CASE("InterruptCleanup tracks a path only while it lives", "[interrupt]") {
    const int before = hls4pc::tracked_interrupt_paths();
    {
        hls4pc::InterruptCleanup a("/tmp/some.partial.1");
        hls4pc::InterruptCleanup b;
        b.track("relative.tmp.1");
        CHECK(hls4pc::tracked_interrupt_paths() == before + 2);
        b.release();
        CHECK(hls4pc::tracked_interrupt_paths() == before + 1);
        a.track("/tmp/other");  // replaces, not adds
        CHECK(hls4pc::tracked_interrupt_paths() == before + 1);
    }
    CHECK(hls4pc::tracked_interrupt_paths() == before);
}
