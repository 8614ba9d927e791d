// Every writer of the CLI under a full disk and an exhausted quota (issue 20): the CLI runs
// with tests/shims/write_fault.cpp preloaded, which fails writes to the files of one
// directory with ENOSPC or EDQUOT after a few bytes, as a filling disk does. Each writer
// must exit 2 naming its output and the reason, and leave that directory exactly as it was:
// an earlier file of the same name intact, nothing partial, no staging file.
#include <catch2/catch.hpp>

#include <filesystem>
#include <fstream>
#include <map>
#include <string>
#include <vector>

#include "support/run_cli.hpp"
#include "support/scratch.hpp"
#include "support/tree_snapshot.hpp"

namespace fs = std::filesystem;
using Catch::Matchers::Contains;
using testsupport::run_cli;
using testsupport::ScratchDir;
using testsupport::shell_word;
using testsupport::slurp;

namespace {

struct Writer {
    const char* name;
    std::string command;  // `{out}`: the output inside the faulty directory; `{aux}`: a healthy one
    const char* output;   // the output's name
    bool directory;       // a directory output: an earlier one is made by the same command
    std::string prepare;  // run first, without the fault (inputs in {aux})
    bool slow = false;  // a long run (the FIFO search): under the first fault only
};

std::string expand(std::string s, const std::string& out, const std::string& aux) {
    for (const auto& [key, value] : {std::pair<std::string, std::string>{"{out}", out}, {"{aux}", aux}})
        for (std::size_t p; (p = s.find(key)) != std::string::npos;) s.replace(p, key.size(), value);
    return s;
}

std::string fault_env(const fs::path& dir, const char* err, long long after_bytes) {
    // ASan wants its runtime first in the library list; the shim only stands in front of it.
    return "LD_PRELOAD=" + shell_word(HLS4PC_WRITE_FAULT_SHIM) + " HLS4PC_FAULT_DIR=" + shell_word(dir.string()) +
           " HLS4PC_FAULT_ERRNO=" + err + " HLS4PC_FAULT_AFTER_BYTES=" + std::to_string(after_bytes) +
           " ASAN_OPTIONS=\"${ASAN_OPTIONS:+$ASAN_OPTIONS:}verify_asan_link_order=0\"";
}

const std::vector<Writer>& writers() {
    static const std::string src = HLS4PC_SOURCE_DIR;
    static const std::vector<Writer> w = {
        {"run --report", "run --functional --limit 4 --report {out}", "r.json", false, ""},
        {"run --html", "run --functional --limit 4 --html {out}", "r.html", false, ""},
        {"run --confusion", "run --functional --limit 4 --confusion {out}", "c.csv", false, ""},
        {"run --sweep-csv", "run --functional --limit 4 --sweep-precision 8/8 --sweep-csv {out}", "s.csv", false, ""},
        {"run --sweep-svg", "run --functional --limit 4 --sweep-precision 8/8 --sweep-svg {out}", "s.svg", false, ""},
        {"run --vcd", "run --synthetic --frames 1 --no-fifo-search --vcd {out}", "t.vcd", false, ""},
        {"run --write-depths", "run --synthetic --frames 3 --write-depths {out}", "d.yaml", false, "", true},
        {"run --dump-dir", "run --synthetic --frames 1 --functional --dump-dir {out}", "dumps", true, ""},
        {"estimate --report", "estimate --report {out}", "e.json", false, ""},
        {"estimate --html", "estimate --html {out}", "e.html", false, ""},
        {"estimate --write-csynth", "estimate --write-csynth {out}", "csynth", true, ""},
        {"sweep --out", "sweep --set knn.pes=1,2 --out {out}", "sweep.csv", false, ""},
        {"sweep --pareto-svg", "sweep --set knn.pes=1,2 --pareto-svg {out}", "pareto.svg", false, ""},
        {"sweep-merge --out", "sweep-merge {aux}/shard.csv --out {out}", "merged.csv", false,
         "sweep --set knn.pes=1,2 --out {aux}/shard.csv"},
        {"fold --out", "fold --schedule ideal --target-sps 60 --device zcu102 --out {out}", "f.yaml", false, ""},
        {"export-hls --out", "export-hls --out {out}", "export", true, ""},
        {"export-hls --project", "export-hls --project {out}", "project", true, ""},
        {"make-dataset --out (HDF5)",
         "make-dataset --out {out} --classes 3 --per-class 10 --test-per-class 3 --points 16 --seed 1", "data", true,
         ""},
        {"calibrate --write-hw", "calibrate --csynth {aux}/reports --write-hw {out}", "cal.yaml", false,
         "estimate --write-csynth {aux}/reports"},
    };
    return w;
}

}  // namespace

TEST_CASE("every writer under ENOSPC and EDQUOT: exit 2 naming the output, the directory as it was",
          "[app][faults]") {
    ScratchDir dir("write-fault");
    const fs::path aux = dir.file("aux");
    fs::create_directories(aux);
    int checked = 0;
    for (const auto& w : writers()) {
        // The first write fails, or one after 64 bytes (the file begun, as on a filling disk).
        for (const auto& [err, after_bytes] : {std::pair<const char*, int>{"ENOSPC", 0}, {"ENOSPC", 64}, {"EDQUOT", 0}}) {
            if (w.slow && (std::string(err) != "ENOSPC" || after_bytes != 0)) continue;
            const fs::path faulty = fs::path(dir.file("out")) / (std::to_string(checked) + "-" + err);
            fs::create_directories(faulty);
            const std::string out = (faulty / w.output).string();
            INFO(w.name << " under " << err << " after " << after_bytes << " bytes");
            if (!w.prepare.empty()) {
                const auto p = run_cli(expand(w.prepare, out, aux.string()));
                INFO(p.err);
                REQUIRE(p.exit_code == 0);
            }
            const std::string command = expand(w.command, shell_word(out), aux.string());
            if (w.directory) {  // an earlier output of the same command
                const auto first = run_cli(command);
                INFO(first.err);
                REQUIRE(first.exit_code == 0);
            } else {
                std::ofstream(out) << "the earlier " << w.output << "\n";
            }
            const auto before = testsupport::tree_snapshot(faulty);
            const auto r = testsupport::run_cli_env(fault_env(faulty, err, after_bytes), command);
            INFO(r.err);
            CHECK(r.exit_code == 2);
            CHECK_THAT(r.err, Contains(w.output));
            // strerror's words, HDF5's writes too (io/hdf5_errors.cpp keeps them from the failing call).
            CHECK_THAT(r.err, Contains(std::string(err) == "ENOSPC" ? "No space left on device" : "Disk quota exceeded"));
            const auto after = testsupport::tree_snapshot(faulty);
            INFO("the faulty directory changed:\n" << testsupport::tree_difference(before, after));
            CHECK(after == before);
            ++checked;
        }
    }
    WARN(checked << " writer x fault cases checked");
}

// A missing parent directory is not among them: writers create it (mkdir -p), as Vivado's
// and FINN's outputs do.
TEST_CASE("every writer refuses an output it cannot make, before its run: read-only, through a file, a name "
          "too long",
          "[app][faults]") {
    ScratchDir dir("bad-output");
    const fs::path aux = dir.file("aux");
    fs::create_directories(aux);
    std::ofstream(dir.file("plain.txt")) << "a file, not a directory\n";
    struct Place {
        const char* what;
        std::string parent;  // the output goes into it
        const char* reason;  // strerror's words
    };
    const std::vector<Place> places = {
        {"read-only", dir.file("ro"), "Read-only file system"},
        {"through a regular file", dir.file("plain.txt"), "Not a directory"},
    };
    fs::create_directories(dir.file("ro"));
    int checked = 0;
    for (const auto& w : writers()) {
        for (const auto& p : places) {
            INFO(w.name << ", output " << p.what);
            if (!w.prepare.empty()) REQUIRE(run_cli(expand(w.prepare, "", aux.string())).exit_code == 0);
            const std::string out = p.parent + "/" + w.output;
            const std::string env = std::string(p.what) == "read-only"
                                        ? fault_env(dir.file("ro"), "ENOSPC", 0) + " HLS4PC_FAULT_READ_ONLY=1"
                                        : "";
            const auto before = testsupport::tree_snapshot(dir.path);
            const auto r = testsupport::run_cli_env(env, expand(w.command, shell_word(out), aux.string()));
            INFO(r.err);
            CHECK(r.exit_code == 2);
            CHECK_THAT(r.err, Contains(w.output));
            CHECK_THAT(r.err, Contains(p.reason));
            CHECK_THAT(r.err, !Contains("simulating"));  // refused before the run
            const auto after = testsupport::tree_snapshot(dir.path);
            INFO("changed:\n" << testsupport::tree_difference(before, after));
            CHECK(after == before);
            ++checked;
        }
        // A name longer than the file system's limit (255 bytes a component).
        const std::string out = dir.file(std::string(300, 'n') + "-" + w.output);
        const auto r = run_cli(expand(w.command, shell_word(out), aux.string()));
        INFO(w.name << ", a 300-character name: " << r.err);
        CHECK(r.exit_code == 2);
        CHECK_THAT(r.err, Contains("File name too long"));
        ++checked;
    }
    WARN(checked << " writer x bad output cases checked");
}
