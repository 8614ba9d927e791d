// `hls4pc-sim run` and `estimate` end to end on the bundled defaults, as a user runs them.
#include <catch2/catch.hpp>

#include <filesystem>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "fixed/format.hpp"
#include "fixed/hex_dump.hpp"
#include "support/run_cli.hpp"
#include "support/scratch.hpp"

using testsupport::run_cli;
using testsupport::ScratchDir;
using Catch::Matchers::Contains;

TEST_CASE("run on synthetic clouds: report keys, dumps, VCD, and --functional's bits", "[app][run]") {
    ScratchDir dir("run-cli");
    const std::string report = dir.file("run.json"), vcd = dir.file("run.vcd"), dumps = dir.file("dumps");
    auto r = run_cli("run --synthetic --frames 2 --report " + report + " --vcd " + vcd + " --dump-dir " + dumps);
    INFO(r.err);
    REQUIRE(r.exit_code == 0);
    CHECK_THAT(r.out, Contains("cycles/frame") && Contains("bottleneck") && Contains("GOPS"));
    const auto j = nlohmann::json::parse(testsupport::slurp(report));
    // The keys scripts use (docs/run-report.md).
    for (const char* k : {"cycles_per_frame", "samples_per_second", "latency_cycles", "bottleneck", "gops"})
        CHECK(j["throughput"].contains(k));
    CHECK(j["throughput"]["cycles_per_frame"].get<double>() > 0);
    CHECK(j["weights"].get<std::string>().find("seeded random") != std::string::npos);
    REQUIRE(j["stages"].size() > 50);
    for (const auto& s : j["stages"])
        for (const char* k : {"name", "kind", "busy_cycles", "stall_in_cycles", "stall_out_cycles"})
            CHECK(s.contains(k));
    REQUIRE(j["fifos"].size() > 50);
    for (const auto& f : j["fifos"]) {
        for (const char* k : {"name", "width_bits", "depth", "max_occupancy", "min_depth"}) CHECK(f.contains(k));
        CHECK(f["min_depth"].get<long long>() <= f["depth"].get<long long>());
        CHECK(f["max_occupancy"].get<long long>() <= f["depth"].get<long long>());
    }
    REQUIRE(j["frames"].size() == 2);
    CHECK(j["frames"][0].contains("predicted"));
    CHECK(j["frames"][0].contains("overflows"));
    CHECK(j.contains("overflows"));
    CHECK(j.contains("knn_inf_hazards"));

    // Dumps: one per channel and frame plus a manifest; each parses with its lanes and
    // width, and the input stream holds 512 points.
    const auto manifest = nlohmann::json::parse(testsupport::slurp(dumps + "/manifest.json"));
    CHECK(manifest["frames"] == 2);
    CHECK(manifest["source"] == "systemc");
    const auto& streams = manifest["streams"];
    CHECK(streams.size() == j["fifos"].size());
    for (int f = 0; f < 2; ++f)
        for (const auto& m : streams) {
            const std::string file = dumps + "/" + std::to_string(f) + "/" + m["file"].get<std::string>();
            const auto words = hls4pc::fx::read_hex_dump(file, m["lanes"].get<int>(),
                                                         hls4pc::fx::Format::parse(m["format"].get<std::string>()).width);
            CHECK(words.size() == m["words"].get<std::size_t>());
        }
    CHECK(streams[0]["file"] == "000_input_out0.hex");
    CHECK(streams[0]["channel"] == "input->points.split");
    CHECK(streams[0]["words"] == 512);

    // VCD: a header GTKWave reads, with FIFO and stage variables and value changes.
    const std::string v = testsupport::slurp(vcd);
    CHECK_THAT(v, Contains("$timescale 10 ns $end") && Contains("$enddefinitions $end"));
    CHECK_THAT(v, Contains("s1_group") && Contains("#0"));

    // --functional: the same predictions and scores, no FIFOs.
    const std::string freport = dir.file("functional.json");
    r = run_cli("run --synthetic --frames 2 --functional --report " + freport);
    REQUIRE(r.exit_code == 0);
    const auto fj = nlohmann::json::parse(testsupport::slurp(freport));
    CHECK(fj["mode"] == "functional");
    for (int f = 0; f < 2; ++f) {
        CHECK(fj["frames"][f]["predicted"] == j["frames"][f]["predicted"]);
        CHECK(fj["frames"][f]["scores"] == j["frames"][f]["scores"]);
    }
}

TEST_CASE("estimate on the defaults and the paper preset", "[app][estimate]") {
    ScratchDir dir("estimate-cli");
    auto r = run_cli("estimate --report " + dir.file("e.json"));
    REQUIRE(r.exit_code == 0);
    const auto j = nlohmann::json::parse(testsupport::slurp(dir.file("e.json")));
    // As written (the default) the unpartitioned weight memories bound the widest MVAUs; the
    // ideal schedule's bottleneck is the first grouper (docs/hw-config.md).
    CHECK(j["throughput"]["schedule"] == "as-written (Vivado HLS 2019.2)");
    CHECK(j["throughput"]["bottleneck_ideal"] == "s1.group");
    CHECK(j["throughput"]["cycles_per_frame_ideal"] == 556547);
    CHECK(j["throughput"]["cycles_per_frame"].get<std::uint64_t>() > 556547);
    CHECK(j["throughput"]["macs_per_frame"].get<double>() == Approx(648.34e6).epsilon(1e-4));
    CHECK_THAT(r.out, Contains("largest gaps to the ideal schedule") && Contains("weightMem"));
    r = run_cli("estimate --schedule ideal --report " + dir.file("i.json"));
    REQUIRE(r.exit_code == 0);
    const auto ji = nlohmann::json::parse(testsupport::slurp(dir.file("i.json")));
    CHECK(ji["throughput"]["bottleneck"] == "s1.group");
    CHECK(ji["throughput"]["cycles_per_frame"] == 556547);
    CHECK(ji["stages"][0]["schedule"] == "ideal");
    r = run_cli("estimate --schedule fastest");
    CHECK(r.exit_code == 2);
    CHECK_THAT(r.err, Contains("--schedule"));
    r = run_cli("estimate --hls-tool vivado-2018");
    CHECK(r.exit_code == 2);
    r = run_cli(std::string("estimate --hw ") + HLS4PC_SOURCE_DIR + "/hw_config/paper_zc706.yaml");
    CHECK(r.exit_code == 0);
    CHECK_THAT(r.out, Contains("paper-zc706"));
    // The paper preset refuses a model that is not the paper's.
    r = run_cli(std::string("estimate --hw ") + HLS4PC_SOURCE_DIR + "/hw_config/paper_zc706.yaml --model " +
                HLS4PC_SOURCE_DIR + "/models/pointmlp_elite.yaml");
    CHECK(r.exit_code == 2);
}

TEST_CASE("run and estimate: bad input exits 2 naming the file, and writes nothing", "[app][run]") {
    ScratchDir dir("run-cli-bad");
    auto r = run_cli("run --hw " + dir.file("missing.yaml") + " --report " + dir.file("r.json"));
    CHECK(r.exit_code == 2);
    CHECK_THAT(r.err, Contains("missing.yaml"));
    CHECK_FALSE(std::filesystem::exists(dir.file("r.json")));
    std::ofstream(dir.file("bad.yaml")) << "base: " << HLS4PC_SOURCE_DIR
                                        << "/hw_config/zc706_pointmlp_lite.yaml\nlayers:\n  s1.transfer: {pe: 3}\n";
    r = run_cli("estimate --hw " + dir.file("bad.yaml"));
    CHECK(r.exit_code == 2);
    CHECK_THAT(r.err, Contains(dir.file("bad.yaml") + ": field 'layers.s1.transfer.pe': got '3'") &&
                          Contains("channels of layer 's1.transfer': 1, 2, 4, 8, 16"));
    r = run_cli("run --synthetic --frames 0");
    CHECK(r.exit_code == 2);
    // A FIFO configured too shallow for the grouper's bursts slows the run, it does not hang it;
    // a cycle limit below what the frames need ends it with a diagnosis and exit 2.
    r = run_cli("run --synthetic --frames 1 --no-fifo-search --max-cycles 1000 --report " + dir.file("r2.json"));
    CHECK(r.exit_code == 2);
    CHECK_THAT(r.err, Contains("limit of 1000 cycles") && Contains("Waiting"));
    CHECK_FALSE(std::filesystem::exists(dir.file("r2.json")));
}

TEST_CASE("cli: --version, and global options after the subcommand", "[app][cli]") {
    auto r = run_cli("--version");
    CHECK(r.exit_code == 0);
    CHECK_THAT(r.out, Contains("hls4pc-sim ") && Contains("."));
    r = run_cli("run --synthetic --frames 1 --no-fifo-search");
    REQUIRE(r.exit_code == 0);
    CHECK_THAT(r.err, Contains("[info]"));
    r = run_cli("run --synthetic --frames 1 --no-fifo-search --log-level warn");
    CHECK(r.exit_code == 0);
    CHECK_THAT(r.err, !Contains("[info]"));
    r = run_cli("estimate --log-level nonsense");
    CHECK(r.exit_code == 2);
    CHECK_THAT(r.err, Contains("--log-level") && Contains("nonsense"));
}

TEST_CASE("run: one simulated frame reports the estimate's cycles/frame, not its latency", "[app][run]") {
    ScratchDir dir("run-cli-one-frame");
    const std::string one = dir.file("one.json"), two = dir.file("two.json");
    auto r = run_cli("run --synthetic --frames 1 --no-fifo-search --report " + one);
    REQUIRE(r.exit_code == 0);
    CHECK_THAT(r.out, Contains("1 frame gives only the latency") && Contains("--frames >= 2"));
    const auto j = nlohmann::json::parse(testsupport::slurp(one));
    CHECK(j["throughput"]["source"] == "estimate");
    CHECK(j["throughput"]["cycles_per_frame"] == j["throughput"]["estimate_cycles_per_frame"]);
    CHECK(j["throughput"]["latency_cycles"].get<double>() > j["throughput"]["cycles_per_frame"].get<double>());
    CHECK_THAT(j["throughput"]["note"].get<std::string>(), Contains("latency"));
    r = run_cli("run --synthetic --frames 2 --no-fifo-search --report " + two);
    REQUIRE(r.exit_code == 0);
    const auto k = nlohmann::json::parse(testsupport::slurp(two));
    CHECK(k["throughput"]["source"] == "systemc");
    CHECK_FALSE(k["throughput"].contains("note"));
    // Every stage's II is a number; the pools' is their fold (channels / SIMD words a pixel,
    // the library's MaxPool1D), flagged ii_fold.
    int folds = 0;
    for (const auto& st : k["stages"]) {
        REQUIRE(st["ii"].is_number_unsigned());
        if (st["ii_fold"].get<bool>()) {
            ++folds;
            CHECK(st["ii"].get<int>() > 1);
        }
    }
    CHECK(folds == 5);
}

TEST_CASE("run: an output the run would not write is exit 2 before anything runs", "[app][run]") {
    ScratchDir dir("run-cli-unwritten");
    struct Case {
        std::string args, file, option, says;
    };
    const std::vector<Case> cases = {
        {"run --synthetic --frames 1 --sweep-csv ", "s.csv", "--sweep-csv", "--sweep-precision"},
        {"run --synthetic --frames 1 --sweep-svg ", "s.svg", "--sweep-svg", "--sweep-precision"},
        {"run --synthetic --frames 1 --functional --vcd ", "t.vcd", "--vcd", "--functional"},
        {"run --float --vcd ", "t2.vcd", "--vcd", "--float"},
        {"run --float --dump-dir ", "dumps", "--dump-dir", "--float"},
        {"run --synthetic --frames 1 --confusion ", "c.csv", "--confusion", "no labels"},
    };
    for (const auto& c : cases) {
        const std::string path = dir.file(c.file);
        const auto r = run_cli(c.args + path + " --report " + dir.file("r.json"));
        INFO(c.args << ": " << r.err);
        CHECK(r.exit_code == 2);
        CHECK_THAT(r.err, Contains(c.option) && Contains(path) && Contains(c.says));
        CHECK_FALSE(std::filesystem::exists(path));
        CHECK_FALSE(std::filesystem::exists(dir.file("r.json")));
    }
}

TEST_CASE("run on the bundled defaults: the procedural data set and its trained weights", "[app][run]") {
    ScratchDir dir("run-cli-defaults");
    const std::string report = dir.file("run.json");
    auto r = run_cli("run --limit 12 --frames 2 --no-fifo-search --report " + report);
    INFO(r.err);
    REQUIRE(r.exit_code == 0);
    CHECK_THAT(r.out, Contains("fixed point  OA") && Contains("float        OA") && Contains("agreement") &&
                          Contains("cycles/frame") && Contains("resources on zc706"));
    const auto j = nlohmann::json::parse(testsupport::slurp(report));
    CHECK_THAT(j["weights"].get<std::string>(), Contains("data/procedural40/pointmlp_lite_w8a8.h5"));
    CHECK(j["accuracy"]["samples"] == 12);
    CHECK(j["accuracy"].contains("agreement_fixed_float"));
    // The model file's published figures beside the run's, and the weights' own provenance.
    CHECK_THAT(r.out, Contains("published    OA 91.53% quantized, 91.69% float: the HLS4PC paper"));
    CHECK(j["accuracy"]["published"]["oa_fixed"].get<double>() == 0.9153);
    CHECK(j["accuracy"]["published"]["oa_float"].get<double>() == 0.9169);
    CHECK_THAT(j["accuracy"]["weights_training"].get<std::string>(), Contains("models/train_pointmlp_lite.py"));
    CHECK(j["layers"].size() == 28);
    CHECK(j["resources"]["device"]["name"] == "zc706");
    // The SystemC frames' bits were checked against the functional path inside the run; the
    // trained model's formats take the exact GEMM path, so this is quick.
    CHECK(j["wall_seconds"].get<double>() < 120);
}
