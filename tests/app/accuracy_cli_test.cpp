// Accuracy runs end to end on a tiny model and a tiny procedural data set: OA/mA and the
// per-class table agree with the confusion matrix; fixed point agrees with the float
// reference; the bits do not depend on the thread count; the precision sweep writes its
// CSV and SVG; bad data is exit 2 and writes nothing.
#include <catch2/catch.hpp>

#include <nlohmann/json.hpp>
#include <sstream>

#include "accuracy/evaluation.hpp"
#include "graph/builder.hpp"
#include "io/weights_file.hpp"
#include "pipeline/pipeline_fixtures.hpp"
#include "support/run_cli.hpp"

using namespace hls4pc;
using Catch::Matchers::Contains;
using Catch::Matchers::EndsWith;
using testsupport::run_cli;
using testsupport::ScratchDir;

namespace {

struct Tiny {
    std::string model, hw, weights, data;
};

// 4 classes of the procedural set, 3 test clouds each, 64 points; the tiny model (10
// classes) with its seeded random weights written as a weights file with floats.
Tiny make_tiny(const ScratchDir& dir) {
    Tiny t;
    t.model = testsupport::write_text(dir, "model.yaml", testsupport::tiny_model_yaml());
    t.hw = testsupport::write_text(dir, "hw.yaml", testsupport::tiny_hw_yaml());
    t.data = dir.file("data");
    const auto r = run_cli("make-dataset --out " + t.data + " --classes 4 --per-class 1 --test-per-class 3 --points 64 --seed 5");
    REQUIRE(r.exit_code == 0);
    const auto m = graph::load_model_spec(t.model);
    const auto h = graph::load_hw_spec(t.hw);
    graph::BuildOptions b;
    b.seed = 9;
    io::WeightsFile w = accuracy::dequantized_weights(graph::build_graph(m, h, b));
    w.model = m.name;
    t.weights = dir.file("w.h5");
    io::write_weights_file(t.weights, w);
    return t;
}

std::string common(const Tiny& t) {
    return "--model " + t.model + " --hw " + t.hw + " --weights " + t.weights + " --data " + t.data + "/test_files.txt";
}

}  // namespace

TEST_CASE("accuracy run: OA, mA, confusion, fixed vs float, threads", "[app][accuracy]") {
    ScratchDir dir("accuracy-cli");
    const Tiny t = make_tiny(dir);
    const std::string report = dir.file("r.json"), confusion = dir.file("c.csv");
    auto r = run_cli("run " + common(t) + " --frames 2 --no-fifo-search --threads 2 --report " + report +
                     " --confusion " + confusion);
    INFO(r.err);
    REQUIRE(r.exit_code == 0);
    CHECK_THAT(r.out, Contains("OA") && Contains("mA") && Contains("agreement") && Contains("cycles/frame"));
    const auto j = nlohmann::json::parse(testsupport::slurp(report));
    const auto& a = j["accuracy"];
    CHECK(a["samples"] == 12);
    // OA and mA from the per-class table, recomputed here.
    std::uint64_t correct = 0, total = 0;
    double class_sum = 0;
    int classes = 0;
    for (const auto& c : a["per_class"]) {
        correct += c["correct"].get<std::uint64_t>();
        total += c["total"].get<std::uint64_t>();
        if (c["total"].get<int>() > 0) {
            class_sum += c["correct"].get<double>() / c["total"].get<double>();
            ++classes;
        }
    }
    CHECK(total == 12);
    CHECK(classes == 4);
    CHECK(a["oa"].get<double>() == Approx((double)correct / 12));
    CHECK(a["ma"].get<double>() == Approx(class_sum / 4));
    CHECK(a["per_class"][0]["name"] == "sphere");
    // The confusion matrix: a row per class, its diagonal = per-class correct.
    std::ifstream in(confusion);
    std::string line;
    std::getline(in, line);
    CHECK_THAT(line, Contains("true\\predicted,sphere"));
    std::uint64_t diagonal = 0;
    for (int row = 0; std::getline(in, line); ++row) {
        std::stringstream ss(line);
        std::string cell;
        std::getline(ss, cell, ',');
        for (int col = 0; std::getline(ss, cell, ','); ++col)
            if (col == row) diagonal += std::stoull(cell);
    }
    CHECK(diagonal == correct);
    // Fixed point and the float reference (same weights, same groups) mostly agree, and the
    // per-layer errors are there for every MVAU layer.
    CHECK(a["agreement_fixed_float"].get<double>() >= 0.5);
    CHECK(a["max_logit_diff"].get<double>() >= 0);
    CHECK(j["layers"].size() == 11);  // embed, s1 (transfer + 4), s2 (transfer + 2), fc1, fc2
    for (const auto& l : j["layers"]) CHECK(l["rms_error"].get<double>() <= l["max_error"].get<double>());
    // One thread gives the same predictions and scores.
    const std::string report1 = dir.file("r1.json");
    r = run_cli("run " + common(t) + " --functional --threads 1 --report " + report1);
    REQUIRE(r.exit_code == 0);
    const auto j1 = nlohmann::json::parse(testsupport::slurp(report1));
    REQUIRE(j1["frames"].size() == 12);
    for (int f = 0; f < 2; ++f) CHECK(j1["frames"][f]["scores"] == j["frames"][f]["scores"]);
    CHECK(j1["accuracy"]["oa"] == a["oa"]);
}

TEST_CASE("precision sweep writes CSV and SVG, --float runs the reference alone", "[app][accuracy]") {
    ScratchDir dir("accuracy-sweep");
    const Tiny t = make_tiny(dir);
    const std::string csv = dir.file("s.csv"), svg = dir.file("s.svg");
    auto r = run_cli("run " + common(t) + " --functional --sweep-precision 4/4,16/16 --sweep-csv " + csv +
                     " --sweep-svg " + svg);
    INFO(r.err);
    REQUIRE(r.exit_code == 0);
    const std::string c = testsupport::slurp(csv);
    CHECK_THAT(c, Contains("precision,weight_bits,act_bits,model_kib,oa,ma,agreement_fixed_float\n4/4,4,4,"));
    CHECK_THAT(c, Contains("\n16/16,16,16,"));
    // A --functional base runs no float reference: no agreement to give (an empty CSV field,
    // n/a in the table), not 0%.
    CHECK_THAT(c, Contains(",\n16/16,") && EndsWith(",\n"));
    CHECK_THAT(r.out, Contains("precision sweep") && Contains("n/a"));
    CHECK_THAT(testsupport::slurp(svg), Contains("<svg") && Contains("4/4") && Contains("16/16") &&
                                            Contains("accuracy against model size (12 clouds)"));
    // Without --weights on real data: a loud warning that the accuracy is chance level.
    r = run_cli("run --model " + t.model + " --hw " + t.hw + " --data " + t.data + "/test_files.txt --functional");
    CHECK(r.exit_code == 0);
    CHECK_THAT(r.err, Contains("no --weights") && Contains("seeded random") && Contains("chance level"));
    CHECK_THAT(run_cli("run " + common(t) + " --functional").err, !Contains("chance level"));
    r = run_cli("run " + common(t) + " --precision 6/6 --functional");
    CHECK(r.exit_code == 0);
    CHECK_THAT(r.out, Contains("requantized to 6/6"));
    r = run_cli("run " + common(t) + " --float --report " + dir.file("f.json"));
    REQUIRE(r.exit_code == 0);
    const auto f = nlohmann::json::parse(testsupport::slurp(dir.file("f.json")));
    CHECK(f["mode"] == "float");
    CHECK(f["accuracy"]["samples"] == 12);
}

TEST_CASE("accuracy run: bad data and precision are exit 2, nothing written", "[app][accuracy]") {
    ScratchDir dir("accuracy-bad");
    const Tiny t = make_tiny(dir);
    std::ofstream(dir.file("junk.h5")) << "junk";
    auto r = run_cli("run --model " + t.model + " --hw " + t.hw + " --data " + dir.file("junk.h5") + " --report " +
                     dir.file("r.json"));
    CHECK(r.exit_code == 2);
    CHECK_THAT(r.err, Contains("junk.h5"));
    CHECK_FALSE(std::filesystem::exists(dir.file("r.json")));
    r = run_cli("run " + common(t) + " --precision 8 --functional");
    CHECK(r.exit_code == 2);
    CHECK_THAT(r.err, Contains("--precision") && Contains("W/A"));
    // The tiny model needs 64 points: a data set of 32-point clouds does not have them.
    REQUIRE(run_cli("make-dataset --out " + dir.file("small") + " --classes 2 --per-class 1 --points 32 --seed 1").exit_code == 0);
    r = run_cli("run --model " + t.model + " --hw " + t.hw + " --data " + dir.file("small"));
    CHECK(r.exit_code == 2);
    CHECK_THAT(r.err, Contains("32") && Contains("64"));
}

TEST_CASE("precision sweep: no SystemC frames unless --frames asks for them", "[app][accuracy]") {
    ScratchDir dir("accuracy-sweep-systemc");
    const Tiny t = make_tiny(dir);
    const std::string a = dir.file("a.json"), b = dir.file("b.json");
    auto r = run_cli("run " + common(t) + " --no-fifo-search --sweep-precision 8/8 --report " + a);
    INFO(r.err);
    REQUIRE(r.exit_code == 0);
    CHECK_THAT(r.out, Contains("--sweep-precision runs no SystemC frames unless asked") && Contains("precision sweep"));
    CHECK_THAT(r.err, !Contains("simulating"));
    auto j = nlohmann::json::parse(testsupport::slurp(a));
    CHECK(j["mode"] == "functional");
    CHECK(j["throughput"]["frames_simulated"] == 0);
    CHECK(j["frames"].size() == 12);
    // The base run keeps its float reference (the sweep's agreement is against it).
    CHECK(j["precision_sweep"][0]["agreement_fixed_float"].is_number());
    r = run_cli("run " + common(t) + " --no-fifo-search --sweep-precision 8/8 --frames 2 --report " + b);
    REQUIRE(r.exit_code == 0);
    CHECK_THAT(r.out, Contains("throughput (SystemC, 2 frames"));
    j = nlohmann::json::parse(testsupport::slurp(b));
    CHECK(j["mode"] == "systemc");
    CHECK(j["throughput"]["frames_simulated"] == 2);
}

TEST_CASE("accuracy text: misclassified frames first, by class name, and per-class accuracy", "[app][accuracy]") {
    ScratchDir dir("accuracy-text");
    const Tiny t = make_tiny(dir);
    const std::string report = dir.file("r.json");
    // Seeded random weights: most of the 12 clouds are misclassified.
    const auto r = run_cli("run " + common(t) + " --functional --report " + report);
    INFO(r.err);
    REQUIRE(r.exit_code == 0);
    const auto j = nlohmann::json::parse(testsupport::slurp(report));
    const auto& pc = j["accuracy"]["per_class"];
    std::istringstream in(r.out);
    std::string line;
    while (std::getline(in, line) && line.rfind("frames (", 0) != 0) {}
    const std::size_t wrong = 12 - j["accuracy"]["correct"].get<std::size_t>();
    REQUIRE(wrong > 0);
    CHECK_THAT(line, Contains(std::to_string(wrong) + " misclassified, listed first"));
    std::getline(in, line);  // the header
    for (std::size_t i = 0; i < 12; ++i) {
        REQUIRE(std::getline(in, line));
        std::istringstream row(line);
        std::size_t f;
        std::int64_t predicted, label;
        std::string predicted_name, label_name;
        row >> f >> predicted >> predicted_name >> label >> label_name;
        INFO(line);
        CHECK(j["frames"][f]["predicted"] == predicted);
        CHECK(j["frames"][f]["label"] == label);
        CHECK(label_name == pc[label]["name"]);
        CHECK((i < wrong) == (predicted != label));
        std::string mark;
        row >> mark;
        CHECK((mark == "x") == (predicted != label));
    }
    // The per-class table: every class with clouds, correct/total as in the JSON.
    for (const auto& c : pc) {
        if (c["total"] == 0) continue;
        const std::string cell = c["name"].get<std::string>();
        const auto at = r.out.find(cell + " ", r.out.find("per class (fixed point"));
        REQUIRE(at != std::string::npos);
        std::istringstream cellin(r.out.substr(at + cell.size()));
        std::string ratio;
        cellin >> ratio;
        CHECK(ratio == std::to_string(c["correct"].get<int>()) + "/" + std::to_string(c["total"].get<int>()));
    }
}
