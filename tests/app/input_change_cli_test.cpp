// Inputs that change while the CLI reads them (issue 20): the CLI runs with
// tests/shims/read_fault.cpp preloaded, which truncates an input, or rewrites it in place
// with another file's bytes, after a chosen number of bytes have been read from it. Each
// run must end in exit 2 naming the file, or — when the change came after the reader was
// done with the file — exit 0 with the same results as an undisturbed run. Never a crash,
// never other results.
#include <catch2/catch.hpp>

#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "support/run_cli.hpp"
#include "support/scratch.hpp"

namespace fs = std::filesystem;
using Catch::Matchers::Contains;
using testsupport::shell_word;

namespace {

struct Change {
    long long after_bytes;
    std::string to;  // "truncate:N" or "replace:PATH"
};

std::string change_env(const fs::path& file, const Change& c) {
    return "LD_PRELOAD=" + shell_word(HLS4PC_READ_FAULT_SHIM) + " HLS4PC_CHANGE_FILE=" + shell_word(file.string()) +
           " HLS4PC_CHANGE_AFTER_BYTES=" + std::to_string(c.after_bytes) + " HLS4PC_CHANGE_TO=" + shell_word(c.to) +
           " ASAN_OPTIONS=\"${ASAN_OPTIONS:+$ASAN_OPTIONS:}verify_asan_link_order=0\"";
}

// What a run computed (a comparison's failure prints a count, not this): every frame's prediction and scores, and the accuracy.
nlohmann::json results(const fs::path& report) {
    std::ifstream in(report);
    const auto j = nlohmann::json::parse(in);
    nlohmann::json r = {{"frames", nlohmann::json::array()}};
    for (const auto& f : j.at("frames")) r["frames"].push_back({f.at("predicted"), f.at("scores")});
    if (j.contains("accuracy")) r["correct"] = j["accuracy"].value("correct", -1);
    return r;
}

struct Input {
    const char* name;
    fs::path file;                // the input that changes (a copy in the scratch directory)
    std::vector<Change> changes;
};

}  // namespace

TEST_CASE("inputs truncated or rewritten while read: exit 2 naming the file, or the undisturbed results",
          "[app][faults]") {
    testsupport::ScratchDir dir("input-change");
    const std::string src = HLS4PC_SOURCE_DIR;
    const fs::path data = dir.path / "data", other = dir.path / "other";
    for (const auto& [out, seed] : {std::pair{data, "1"}, std::pair{other, "2"}})
        REQUIRE(testsupport::run_cli("make-dataset --out " + shell_word(out.string()) +
                                     " --per-class 1 --test-per-class 2 --points 1024 --compress 0 --seed " + seed)
                    .exit_code == 0);
    const fs::path weights = dir.path / "w.h5", hw = dir.path / "hw_config" / "hw.yaml";
    fs::copy_file(src + "/data/procedural40/pointmlp_lite_w8a8.h5", weights);
    // The hw config with what it names beside it, as in hw_config/.
    fs::create_directories(dir.path / "hw_config");
    const fs::path hw_dir = dir.path / "hw_config";
    for (const char* f : {"latency_defaults.yaml", "operator_latency.yaml", "devices.yaml", "resource_model.yaml"})
        fs::copy_file(src + "/hw_config/" + f, hw_dir / f);
    fs::copy(src + "/models", dir.path / "models", fs::copy_options::recursive);
    fs::copy_file(src + "/hw_config/zc706_pointmlp_lite.yaml", hw);
    const fs::path report = dir.path / "r.json";
    const std::string command = "run --functional --no-float --data " + shell_word(data.string()) + " --weights " +
                                shell_word(weights.string()) + " --hw " + shell_word(hw.string()) + " --report " +
                                shell_word(report.string());
    const auto base = testsupport::run_cli(command);
    INFO(base.err);
    REQUIRE(base.exit_code == 0);
    const nlohmann::json expected = results(report);
    REQUIRE(expected["frames"].size() == 80);

    const fs::path data_file = data / "ply_data_test0.h5";
    const auto half = [](const fs::path& f) { return std::to_string(fs::file_size(f) / 2); };
    const std::string other_data = "replace:" + (other / "ply_data_test0.h5").string();
    const std::vector<Input> inputs = {
        {"data set", data_file,
         {{0, "truncate:0"}, {0, "truncate:" + half(data_file)}, {4096, "truncate:2048"},
          {4096, "truncate:" + half(data_file)}, {(long long)fs::file_size(data_file) / 2, "truncate:4096"},
          {0, other_data}, {4096, other_data}, {(long long)fs::file_size(data_file) / 2, other_data},
          {0, "replace:" + weights.string()}}},
        {"weights", weights,
         {{0, "truncate:0"}, {0, "truncate:" + half(weights)}, {8192, "truncate:" + half(weights)},
          {4096, "replace:" + (fs::path(src) / "data/modelnet40_real_pointmlp_lite_w8a8.h5").string()},
          {0, "replace:" + data_file.string()}}},
        {"hw config", hw,
         {{0, "truncate:0"}, {0, "truncate:" + half(hw)}, {0, "replace:" + src + "/models/pointmlp_lite.yaml"}}},
    };
    for (const auto& in : inputs) {
        // The original back before each case (a change is for one run).
        const fs::path original = dir.path / ("original_" + in.file.filename().string());
        fs::copy_file(in.file, original);
        int refused = 0;
        for (const auto& c : in.changes) {
            fs::copy_file(original, in.file, fs::copy_options::overwrite_existing);
            fs::remove(report);
            INFO(in.name << ": after " << c.after_bytes << " bytes read, " << c.to);
            const auto r = testsupport::run_cli_env(change_env(in.file, c), command);
            INFO("exit " << r.exit_code << "\nstderr: " << r.err);
            CHECK((r.exit_code == 0 || r.exit_code == 2));
            if (r.exit_code == 2) {
                ++refused;
                CHECK_THAT(r.err, Contains(in.file.string()));
                CHECK_FALSE(fs::exists(report));
            } else if (r.exit_code == 0) {
                // The change came after the reader was done with the file.
                const nlohmann::json got = results(report);
                std::size_t differ = 0;
                for (std::size_t f = 0; f < expected["frames"].size(); ++f)
                    differ += f >= got["frames"].size() || got["frames"][f] != expected["frames"][f];
                INFO(differ << " of " << expected["frames"].size() << " frames differ from the undisturbed run's");
                const bool same_results = got == expected;
                CHECK(same_results);
            }
        }
        CHECK(refused > 0);  // the changes did reach the reader
        fs::copy_file(original, in.file, fs::copy_options::overwrite_existing);
    }
}

TEST_CASE("crosscheck of a dump an RTL testbench is still writing: exit 2 naming the file, not a mismatch",
          "[app][faults]") {
    testsupport::ScratchDir dir("input-change-dumps");
    const fs::path expected = dir.path / "sim", actual = dir.path / "hw";
    REQUIRE(testsupport::run_cli("run --synthetic --frames 1 --no-fifo-search --no-float --dump-dir " +
                                 shell_word(expected.string()))
                .exit_code == 0);
    fs::copy(expected, actual, fs::copy_options::recursive);
    const std::string command =
        "crosscheck --expected-dir " + shell_word(expected.string()) + " --actual-dir " + shell_word(actual.string());
    REQUIRE(testsupport::run_cli(command).exit_code == 0);  // identical, undisturbed
    // The largest stream: the testbench is still writing it when crosscheck reads it.
    fs::path biggest;
    for (const auto& e : fs::directory_iterator(actual / "0"))
        if (biggest.empty() || fs::file_size(e.path()) > fs::file_size(biggest)) biggest = e.path();
    const auto size = (long long)fs::file_size(biggest);
    const fs::path original = dir.path / "original.hex";
    fs::copy_file(biggest, original);
    for (const Change& c : {Change{0, "truncate:0"}, Change{4096, "truncate:" + std::to_string(size / 2)},
                            Change{size / 2, "truncate:" + std::to_string(size / 4)}}) {
        fs::copy_file(original, biggest, fs::copy_options::overwrite_existing);
        INFO("after " << c.after_bytes << " bytes read, " << c.to);
        const auto r = testsupport::run_cli_env(change_env(biggest, c), command);
        INFO("exit " << r.exit_code << "\nstderr: " << r.err);
        CHECK(r.exit_code == 2);
        CHECK_THAT(r.err, Contains(biggest.string()));
        CHECK_THAT(r.err, Contains("changed while it was being read"));
    }
}
