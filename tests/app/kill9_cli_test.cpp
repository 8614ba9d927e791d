// kill -9 at any moment of a writer (issue 20): the output afterwards is either the earlier
// one, intact, or the new one, complete — never a truncated file or a half-filled
// directory. Each writer runs many times, killed after a random delay spread over its run
// (a fixed sequence of delays); a kill before the writer starts or after it ends is a trial
// too. SIGKILL runs no handler, so staging paths (`<out>.tmp.<pid>`, `<out>.partial.<pid>`)
// may stay; they are counted, and must never be the output's own name.
#include <catch2/catch.hpp>

#include <chrono>
#include <filesystem>
#include <map>
#include <random>
#include <string>
#include <sys/wait.h>
#include <thread>
#include <vector>

#include "support/run_cli.hpp"
#include "support/scratch.hpp"
#include "support/tree_snapshot.hpp"
#include "support/spawn_cli.hpp"

namespace fs = std::filesystem;
using testsupport::run_cli;
using testsupport::ScratchDir;
using testsupport::slurp;

namespace {

std::vector<std::string> words(const std::string& command, const std::string& out) {
    std::vector<std::string> w;
    std::string cur;
    for (char c : command + " ") {
        if (c != ' ') cur += c;
        else if (!cur.empty()) w.push_back(cur == "{out}" ? out : cur), cur.clear();
    }
    return w;
}

struct KilledWriter {
    const char* name;
    std::string earlier, next;  // two commands writing different outputs to {out}
};

}  // namespace

TEST_CASE("kill -9 at random moments of a writer: the earlier output intact or the new one complete",
          "[app][faults]") {
    const std::vector<KilledWriter> writers = {
        {"estimate --report (a file)", "estimate --report {out}", "estimate --schedule ideal --report {out}"},
        {"export-hls --out (a directory)", "export-hls --out {out}",
         std::string("export-hls --hw ") + HLS4PC_SOURCE_DIR + "/hw_config/paper_zc706.yaml --out {out}"},
        {"make-dataset --out (HDF5 files)",
         "make-dataset --classes 3 --per-class 20 --test-per-class 5 --points 64 --seed 1 --out {out}",
         "make-dataset --classes 3 --per-class 20 --test-per-class 5 --points 64 --seed 2 --out {out}"},
    };
    constexpr int kTrialsPerWriter = 20;
    std::mt19937_64 rng(20261218);
    int trials = 0, kept_earlier = 0, got_new = 0, staging_left = 0;
    for (const auto& w : writers) {
        ScratchDir dir("kill9");
        const std::string out = dir.file("out");
        INFO(w.name);
        const auto run_to_end = [&](const std::string& command) {
            std::string line;
            for (const auto& a : words(command, testsupport::shell_word(out))) line += a + " ";
            const auto res = run_cli(line);
            INFO(res.err);
            REQUIRE(res.exit_code == 0);
        };
        run_to_end(w.next);
        const auto next = testsupport::tree_snapshot(out);
        const auto t0 = std::chrono::steady_clock::now();
        run_to_end(w.earlier);
        const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
        const auto earlier = testsupport::tree_snapshot(out);
        REQUIRE(earlier != next);
        REQUIRE(!earlier.empty());

        for (int t = 0; t < kTrialsPerWriter; ++t) {
            run_to_end(w.earlier);
            REQUIRE(testsupport::tree_snapshot(out) == earlier);
            // Delays over 1.2x a whole run: the last ones kill a writer that has finished.
            const auto delay = std::chrono::duration<double>(std::uniform_real_distribution<double>(0, 1.2 * seconds)(rng));
            const pid_t pid = testsupport::spawn_cli(words(w.next, out), dir.file("err.txt"));
            std::this_thread::sleep_for(delay);
            kill(pid, SIGKILL);
            int status = 0;
            waitpid(pid, &status, 0);
            const auto now = testsupport::tree_snapshot(out);
            INFO("trial " << t << ", killed after " << delay.count() << " s of a " << seconds << " s run");
            CHECK((now == earlier || now == next));
            kept_earlier += now == earlier;
            got_new += now == next;
            staging_left += (int)testsupport::leftovers(dir.path).size();
            for (const auto& l : testsupport::leftovers(dir.path)) fs::remove_all(l);
            ++trials;
        }
    }
    WARN(trials << " kill -9 trials: " << kept_earlier << " left the earlier output, " << got_new
                << " the new one, none anything else; " << staging_left << " staging paths left behind");
}
