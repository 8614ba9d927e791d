// Replays the fuzz targets' committed inputs — the seed corpora (fuzz/corpus/<target>) and the
// regression inputs of crashes found by fuzzing (fuzz/regressions/<target>) — through the
// same target code (fuzz/fuzz_targets.hpp), so that the ordinary and the sanitizer test
// suites keep every fixed crash fixed without clang or libFuzzer. A finding aborts the
// process (the test fails); an InputError is the expected outcome for bad inputs.
#include <catch2/catch.hpp>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

#include "../../fuzz/fuzz_targets.hpp"

namespace fs = std::filesystem;

namespace {

using Target = int (*)(const std::uint8_t*, std::size_t);

std::size_t replay(const std::string& name, Target target) {
    std::size_t n = 0;
    for (const char* kind : {"corpus", "regressions"}) {
        const fs::path dir = fs::path(HLS4PC_SOURCE_DIR) / "fuzz" / kind / name;
        if (!fs::is_directory(dir)) continue;
        std::vector<fs::path> files;
        for (const auto& e : fs::directory_iterator(dir))
            if (e.is_regular_file()) files.push_back(e.path());
        std::sort(files.begin(), files.end());
        for (const auto& f : files) {
            INFO("input " << f.string());
            std::ifstream in(f, std::ios::binary);
            const std::string bytes((std::istreambuf_iterator<char>(in)), {});
            target((const std::uint8_t*)bytes.data(), bytes.size());
            ++n;
        }
    }
    return n;
}

}  // namespace

TEST_CASE("fuzz replay: hex dump inputs", "[bad_inputs][fuzz]") { CHECK(replay("hex_dump", hls4pc::fuzz::hex_dump_target) > 0); }
TEST_CASE("fuzz replay: format string inputs", "[bad_inputs][fuzz]") { CHECK(replay("format", hls4pc::fuzz::format_target) > 0); }
TEST_CASE("fuzz replay: config inputs", "[bad_inputs][fuzz]") { CHECK(replay("config", hls4pc::fuzz::config_target) > 0); }
TEST_CASE("fuzz replay: HDF5 data set inputs", "[bad_inputs][fuzz]") { CHECK(replay("dataset", hls4pc::fuzz::dataset_target) > 0); }
TEST_CASE("fuzz replay: tool report inputs", "[bad_inputs][fuzz]") { CHECK(replay("reports", hls4pc::fuzz::reports_target) > 0); }
TEST_CASE("fuzz replay: VCD trace inputs", "[bad_inputs][fuzz]") { CHECK(replay("vcd", hls4pc::fuzz::vcd_target) > 0); }
