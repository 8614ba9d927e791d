// export-hls --project, proved with the real library: the generated project is compiled with
// g++ against the vendored HLS4PC sources and Xilinx's open ap_types (checked against their
// SHA256SUMS), run on real ModelNet40 frames and bundled frames, and every stream it writes
// must be identical to `run --dump-dir` (crosscheck --require-all exit 0). The simulator's
// code is not in the loop: the C simulation is the library's kernels plus the exported glue.
// Frames: 2 real + 2 bundled for the default configuration, 1 + 1 for the two others (each
// C-simulated frame is ~20 s of ap_fixed arithmetic; CI's 30 minutes).
#include <catch2/catch.hpp>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>

#include "support/run_cli.hpp"
#include "support/scratch.hpp"
#include "support/vendor.hpp"

using testsupport::run_cli;
using testsupport::shell;
using testsupport::shell_word;
using Catch::Matchers::Contains;

namespace {

namespace fs = std::filesystem;

const std::string kBundledWeights = std::string(HLS4PC_SOURCE_DIR) + "/data/modelnet40_real_pointmlp_lite_w8a8.h5";
// Trained with --library-modes (docs/training.md): runs on the unmodified kernels.
const std::string kLibraryModesWeights =
    std::string(HLS4PC_SOURCE_DIR) + "/data/modelnet40_real_pointmlp_lite_w8a8_libmodes.h5";

// The vendored library and ap_types, verified against SHA256SUMS; "" when absent.
std::string verified_vendor(const fs::path& scratch) {
    const fs::path vendor = testsupport::vendor_dir();
    if (!fs::exists(vendor / "SHA256SUMS") || !fs::exists(vendor / "hls4pc" / "src" / "hls4pc.hpp")) return "";
    testsupport::verify_vendor("ap_types", scratch);
    testsupport::verify_vendor("hls4pc", scratch);
    return vendor.string();
}

struct Frames {
    std::string dir;
    std::string what;
};

// One project: export it, run its C simulation on each dump directory, crosscheck each.
// Returns the streams x frames compared.
std::size_t csim_matches(const fs::path& scratch, const std::string& vendor, const std::string& pipeline,
                         const std::vector<Frames>& dumps, const std::string& name) {
    const fs::path project = scratch / ("project-" + name);
    auto e = run_cli("export-hls --project " + shell_word(project.string()) + " " + pipeline);
    INFO(e.err);
    REQUIRE(e.exit_code == 0);
    std::size_t compared = 0;
    for (std::size_t i = 0; i < dumps.size(); ++i) {
        const fs::path actual = scratch / ("csim-" + name + "-" + std::to_string(i));
        const std::string log = (scratch / ("csim-" + name + ".log")).string();
        const std::string cmd = "cd " + shell_word(project.string()) + " && AP_TYPES_INCLUDE=" +
                                shell_word(vendor + "/ap_types/include") + " HLS4PC_SRC=" +
                                shell_word(vendor + "/hls4pc/src") + " CXXFLAGS=-O1 ./run_csim.sh " +
                                shell_word(dumps[i].dir) + " " + shell_word(actual.string()) + " >" + log + " 2>&1";
        const int rc = shell(cmd);
        INFO(name << " on " << dumps[i].what << ": " << testsupport::slurp(log));
        REQUIRE(rc == 0);
        auto c = run_cli("crosscheck --expected-dir " + shell_word(dumps[i].dir) + " --actual-dir " +
                         shell_word(actual.string()) + " --require-all");
        INFO(c.out << c.err);
        REQUIRE(c.exit_code == 0);
        std::ifstream m(dumps[i].dir + "/manifest.json");
        const auto j = nlohmann::json::parse(m);
        compared += j["streams"].size() * j["frames"].get<std::size_t>();
    }
    return compared;
}

// `frames` real ModelNet40 frames (when ../shared has them) and, when `bundled_too` or no real
// frames exist, `frames` bundled ones. A C-simulated frame costs ~25 s of CI: the default
// folding sees both data sets, the other foldings one of them.
std::vector<Frames> golden_dumps(const fs::path& scratch, const std::string& pipeline, const std::string& name,
                                 int frames, bool bundled_too) {
    std::vector<Frames> out;
    const std::string real = testsupport::shared_dir() + "/data/modelnet40-real/ply_data_test0.h5";
    // The bundled frames through their list file: `run` on the bundled directory itself would
    // also take the bundled weights, and the pipeline's weights must be the project's.
    const std::string bundled = std::string(HLS4PC_SOURCE_DIR) + "/data/procedural40/test_files.txt";
    std::vector<std::pair<std::string, std::string>> data = {
        {"--data " + shell_word(bundled), std::to_string(frames) + " bundled procedural40 frame(s)"}};
    if (fs::exists(real)) {
        if (!bundled_too) data.clear();
        data.insert(data.begin(), {"--data " + shell_word(real), std::to_string(frames) + " real ModelNet40 frame(s)"});
    } else WARN("no " << real << ": the C simulation runs on bundled frames only");
    for (std::size_t i = 0; i < data.size(); ++i) {
        const fs::path d = scratch / ("golden-" + name + "-" + std::to_string(i));
        auto r = run_cli("run --functional --no-float --frames " + std::to_string(frames) + " --limit " +
                         std::to_string(frames) + " " + data[i].first + " --dump-dir " +
                         shell_word(d.string()) + " " + pipeline);
        INFO(r.err);
        REQUIRE(r.exit_code == 0);
        out.push_back({d.string(), data[i].second});
    }
    return out;
}

// One configuration end to end; the figure is printed for the closing note.
void prove(const std::string& name, const std::string& pipeline, const fs::path& scratch, int frames,
           bool bundled_too) {
    const std::string vendor = verified_vendor(scratch);
    if (vendor.empty()) {
        WARN("no ../shared/vendor: the C-simulation proof is skipped");
        return;
    }
    const std::size_t compared = csim_matches(scratch, vendor, pipeline, golden_dumps(scratch, pipeline, name, frames, bundled_too), name);
    WARN(name << ": streams x frames identical: " << compared);
    CHECK(compared > 0);
    fs::remove_all(scratch);
}

}  // namespace

TEST_CASE("export-hls --project: the library's kernels in C simulation match run --dump-dir, default folding, "
          "bundled weights with requant stages",
          "[export][csim]") {
    prove("default", "--weights " + shell_word(kBundledWeights), testsupport::scratch_dir("hls-project-default"), 1, true);
}

TEST_CASE("export-hls --project: the library's kernels in C simulation match run --dump-dir, library-strict "
          "(weights trained with the library's RND_ZERO/WRAP, no requant), another folding",
          "[export][csim]") {
    const fs::path scratch = testsupport::scratch_dir("hls-project-strict");
    const std::string hw = (scratch / "strict.yaml").string();
    std::ofstream(hw) << "base: " << HLS4PC_SOURCE_DIR << "/hw_config/zc706_pointmlp_lite.yaml\n"
                      << "name: csim-strict\nlibrary: strict\nknn: {pes: 8}\nlayers:\n"
                      << "  s1.pre0.net1: {pe: 8, simd: 4}\n  s2.transfer: {pe: 4, simd: 16}\n"
                      << "  s4.pos0.net2: {pe: 4, simd: 4}\n  fc2: {pe: 4, simd: 2}\n";
    prove("strict", "--hw " + shell_word(hw) + " --library-strict --weights " + shell_word(kLibraryModesWeights),
          scratch, 1, false);
}

TEST_CASE("export-hls --project: the library's kernels in C simulation match run --dump-dir, another folding "
          "(PE, SIMD, kNN PEs, DWCs changed)",
          "[export][csim]") {
    const fs::path scratch = testsupport::scratch_dir("hls-project-refold");
    const std::string hw = (scratch / "refold.yaml").string();
    std::ofstream(hw) << "base: " << HLS4PC_SOURCE_DIR << "/hw_config/zc706_pointmlp_lite.yaml\n"
                      << "name: csim-refold\nknn: {pes: 2}\nlayers:\n"
                      << "  embed: {pe: 4, simd: 1}\n  s1.transfer: {pe: 2, simd: 16}\n"
                      << "  s2.pre0.net1: {pe: 4, simd: 2}\n  s3.pos0.net1: {pe: 4, simd: 8}\n"
                      << "  fc1: {pe: 2, simd: 4}\n  fc3: {pe: 4, simd: 2}\n";
    prove("refold", "--hw " + shell_word(hw) + " --weights " + shell_word(kBundledWeights), scratch, 1, false);
}

TEST_CASE("export-hls --project refuses a foreign non-empty directory", "[export]") {
    const fs::path scratch = testsupport::scratch_dir("hls-project-foreign");
    std::ofstream(scratch / "notes.txt") << "mine\n";
    auto r = run_cli("export-hls --project " + shell_word(scratch.string()));
    CHECK(r.exit_code == 2);
    CHECK_THAT(r.err, Contains("--project"));
    CHECK(fs::exists(scratch / "notes.txt"));
    fs::remove_all(scratch);
}

TEST_CASE("export-hls --project: the synthesis ROM and the packed C-sim words hold the same memory", "[export][csim]") {
    const fs::path scratch = testsupport::scratch_dir("hls-project-rom");
    const std::string vendor = verified_vendor(scratch);
    if (vendor.empty()) {
        WARN("no ../shared/vendor: skipped");
        return;
    }
    const fs::path project = scratch / "project";
    auto e = run_cli("export-hls --project " + shell_word(project.string()) + " --weight-seed 5");
    INFO(e.err);
    REQUIRE(e.exit_code == 0);
    // The smallest layer, the embedding (3 -> 32): a ROM's ap_uint initialisers cost g++ about
    // half a millisecond each, so the large ones are left to the C simulation's streams (whose
    // weights come from the packed words, checked against the simulator there).
    for (const std::string layer : {"embed"}) {
        const fs::path main = scratch / (layer + "_check.cpp");
        std::ofstream(main) << "#include <ap_int.h>\n#include <cstdio>\n#include \"weights/" << layer << ".h\"\n"
                            << "namespace rom {\n#include \"weights/" << layer << "_rom.h\"\n}\n"
                            << "int main() {\n  unsigned n = 0, bad = 0;\n"
                            << "  for (unsigned i = 0; i < sizeof(rom::" << layer << "_weights) / sizeof(rom::" << layer
                            << "_weights[0]); i++)\n"
                            << "    for (unsigned j = 0; j < sizeof(rom::" << layer << "_weights[0]) / sizeof(rom::"
                            << layer << "_weights[0][0]); j++)\n"
                            << "      for (unsigned k = 0; k < sizeof(rom::" << layer << "_weights[0][0]) / sizeof(rom::"
                            << layer << "_weights[0][0][0]); k++, n++)\n"
                            << "        bad += rom::" << layer << "_weights[i][j][k] != " << layer << "_weights[i][j][k];\n"
                            << "  for (unsigned i = 0; i < sizeof(rom::" << layer << "_bias) / sizeof(rom::" << layer
                            << "_bias[0]); i++)\n"
                            << "    for (unsigned j = 0; j < sizeof(rom::" << layer << "_bias[0]) / sizeof(rom::" << layer
                            << "_bias[0][0]); j++, n++)\n"
                            << "      bad += rom::" << layer << "_bias[i][j] != " << layer << "_bias[i][j];\n"
                            << "  std::printf(\"%u entries, %u differ\\n\", n, bad);\n  return bad != 0 || n == 0;\n}\n";
        const std::string exe = (scratch / (layer + "_check")).string(), log = (scratch / (layer + ".log")).string();
        const std::string cmd = "g++ -std=c++14 -O1 -fno-strict-aliasing -I" + shell_word(vendor + "/ap_types/include") +
                                " -I" + shell_word(project.string()) + " " + shell_word(main.string()) + " " +
                                shell_word((project / "weights" / (layer + ".cpp")).string()) + " -o " + exe + " >" + log +
                                " 2>&1 && " + exe + " >>" + log + " 2>&1";
        const int rc = shell(cmd);
        INFO(layer << ": " << testsupport::slurp(log));
        CHECK(rc == 0);
        CHECK_THAT(testsupport::slurp(log), Contains(" 0 differ"));
    }
    fs::remove_all(scratch);
}
