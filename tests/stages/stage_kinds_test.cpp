// Every stage kind has every piece, found through its descriptor: a kernel that runs, a
// latency model and a resource model that answer for a real stage of that kind, its
// coefficients in hw_config/resource_model.yaml (read here with yaml-cpp, not the loader),
// its latency defaults, an HLS export block, a doc page whose generated section matches the
// descriptor (the drift test), `info KIND` output, and counters the kernel really counts
// under the names the descriptor declares. Adding a kind without one of them fails here.
#include <catch2/catch.hpp>

#include <yaml-cpp/yaml.h>

#include <filesystem>
#include <fstream>
#include <set>
#include <sstream>

#include "export/hls_defines.hpp"
#include "functional/functional_run.hpp"
#include "functional/stage_kernel.hpp"
#include "graph/builder.hpp"
#include "graph/hw_spec.hpp"
#include "graph/model_spec.hpp"
#include "graph/stage_kind.hpp"
#include "io/synthetic_clouds.hpp"
#include "io/yaml_config.hpp"
#include "resources/resource_model_of.hpp"
#include "stages/kind_info.hpp"
#include "stages/stage_command.hpp"
#include "support/run_cli.hpp"
#include "timing/latency_model.hpp"

using namespace hls4pc;
using Catch::Contains;

namespace {

std::string source(const std::string& rel) { return std::string(HLS4PC_SOURCE_DIR) + "/" + rel; }

std::string read_file(const std::string& path) {
    std::ifstream in(path);
    std::stringstream s;
    s << in.rdbuf();
    return s.str();
}

// The default configuration with skip connections, and the embedding's output in the
// trained weights' modes (RND_CONV/SAT: a requant stage after it): every kind appears in it.
graph::Graph every_kind_graph(bool with_weights) {
    graph::HwSpec hw = graph::load_hw_spec(graph::default_hw_path());
    hw.layers["embed"].formats.output = fx::Format::parse("ap_fixed<8,3,AP_RND_CONV,AP_SAT>");
    graph::ModelSpec model = graph::load_model_spec(hw.model);
    model.skip_connections = true;
    graph::BuildOptions b;
    b.with_weights = with_weights;
    return graph::build_graph(model, hw, b);
}

const graph::StageNode* first_of(const graph::Graph& g, const std::string& kind) {
    for (const auto& s : g.stages)
        if (s.kind() == kind) return &s;
    return nullptr;
}

}  // namespace

TEST_CASE("stage kinds: one descriptor per StageConfig alternative, names unique, lookups agree") {
    const auto& kinds = graph::all_stage_kinds();
    REQUIRE(kinds.size() == std::variant_size_v<graph::StageConfig>);
    std::set<std::string> names;
    for (std::size_t i = 0; i < kinds.size(); ++i) {
        CHECK(names.insert(kinds[i]->name).second);
        CHECK(graph::find_stage_kind(kinds[i]->name) == kinds[i]);
        CHECK(&graph::stage_kind(kinds[i]->name) == kinds[i]);
        CHECK(&timing::latency_model(kinds[i]->name) == kinds[i]->latency);
        CHECK(&resources::resource_model_of(kinds[i]->name) == kinds[i]->resources);
    }
    CHECK(graph::find_stage_kind("mvau-conv") == nullptr);
    CHECK_THROWS_AS(graph::stage_kind("fps"), std::logic_error);
}

TEST_CASE("stage kinds: every kind's kernel, latency model, resource model and export block work on a real stage") {
    const graph::Graph g = every_kind_graph(true);
    const auto model = resources::load_resource_model(resources::default_resource_model_path());
    for (const auto* d : graph::all_stage_kinds()) {
        INFO("kind " << d->name << ": a stage of it in the default model with skip connections (a kind no model "
                         "builds cannot be checked end to end: the builder, graph/builder.cpp, must use it)");
        const graph::StageNode* s = first_of(g, d->name);
        REQUIRE(s != nullptr);
        CHECK(&graph::stage_kind_of(s->config) == d);
        CHECK(functional::make_stage_kernel(*s) != nullptr);
        const timing::FrameSchedule f = d->latency->schedule(*s);
        CHECK(f.busy_cycles() > 0);
        CHECK(f.tokens_read(0) == s->pixels_in);
        CHECK_FALSE(d->latency->loops().empty());
        const resources::Resources r = d->resources->estimate(*s, model);
        CHECK(r.lut > 0);
        std::ostringstream out;
        hls::Defines defines(out);
        defines.prefix("X");
        d->hls_defines(defines, *s);
        CHECK_THAT(out.str(), Contains("#define X_"));
        CHECK(d->inputs.size() == s->inputs.size());
        CHECK(d->outputs.size() == s->outputs.size());
    }
}

TEST_CASE("stage kinds: every kind's coefficients and latency defaults are in the data files") {
    const YAML::Node coeffs = YAML::LoadFile(source("hw_config/resource_model.yaml"));
    const YAML::Node latency = YAML::LoadFile(source("hw_config/latency_defaults.yaml"));
    for (const auto* d : graph::all_stage_kinds()) {
        INFO("kind " << d->name);
        const auto section = d->resources->coefficients();
        CHECK(section.name == d->name);
        REQUIRE(coeffs[section.name].IsMap());
        std::set<std::string> in_file;
        for (const auto& kv : coeffs[section.name]) in_file.insert(kv.first.as<std::string>());
        std::set<std::string> in_schema;
        for (const auto& f : section.fields) in_schema.insert(f.key);
        CHECK(in_file == in_schema);
        CHECK(latency[d->name].IsMap());
    }
}

TEST_CASE("stage kinds: every doc page exists and its generated section is the descriptor's (regenerate with "
          "`hls4pc-sim info --write-docs docs/stages`)") {
    for (const auto* d : graph::all_stage_kinds()) {
        INFO("kind " << d->name << ", " << d->doc_page);
        REQUIRE(std::filesystem::exists(source(d->doc_page)));
        const std::string page = read_file(source(d->doc_page));
        CHECK(stages::with_generated_section(page, *d) == page);
        CHECK_THAT(page, Contains(stages::kind_info_markdown(*d)));
    }
}

TEST_CASE("stage kinds: `info` lists every kind and prints each one's parameters, counters and coefficients") {
    const auto list = testsupport::run_cli("info");
    REQUIRE(list.exit_code == 0);
    for (const auto* d : graph::all_stage_kinds()) {
        INFO("kind " << d->name);
        CHECK_THAT(list.out, Contains(d->name + "\t" + d->summary));
        const auto r = testsupport::run_cli("info " + d->name);
        REQUIRE(r.exit_code == 0);
        for (const auto& p : d->params) CHECK_THAT(r.out, Contains(p.name));
        for (const auto& s : d->statistics) CHECK_THAT(r.out, Contains(s.name));
        for (const auto& f : d->resources->coefficients().fields) CHECK_THAT(r.out, Contains(f.key + " = "));
        for (const auto& v : *d->stage_command) CHECK_THAT(r.out, Contains("--variant " + v.variant));
        CHECK_THAT(r.out, Contains("example: ") && Contains("cycles a frame when never stalled"));
    }
    const auto bad = testsupport::run_cli("info mvau-conv");
    CHECK(bad.exit_code == 2);
    CHECK_THAT(bad.err, Contains("mvau-conv") && Contains("label_select"));
}

TEST_CASE("stage kinds: the counters a frame really produces are the ones the descriptors declare") {
    const graph::Graph g = every_kind_graph(true);
    functional::FunctionalPipeline p(g);
    const auto clouds = io::synthetic_clouds(1, g.points, g.point_format, 7);
    const auto r = p.run_frame(clouds.front());
    REQUIRE(r.counters.size() == g.stages.size());
    for (std::size_t i = 0; i < g.stages.size(); ++i) {
        const auto& d = graph::stage_kind_of(g.stages[i].config);
        std::set<std::string> declared;
        for (const auto& s : d.statistics) declared.insert(s.name);
        INFO("stage " << g.stages[i].name);
        for (const auto& [name, count] : r.counters[i].overflows) CHECK(declared.count(name) == 1);
        for (const auto& [name, count] : r.counters[i].hazards) CHECK(declared.count(name) == 1);
    }
}

TEST_CASE("stage kinds: calibrate's stage of every kind reads exactly the parameters its descriptor documents") {
    const auto model = resources::load_resource_model(resources::default_resource_model_path());
    for (const auto* d : graph::all_stage_kinds()) {
        INFO("kind " << d->name);
        // The required keys at 4 (every kind takes that for its sizes), the optional ones absent.
        std::string yaml;
        for (const auto& p : d->calibration_params)
            if (p.default_value.empty()) yaml += p.name + ": 4\n";
        io::ConfigNode n = io::ConfigNode::parse(yaml.empty() ? "{}" : yaml, "params.yaml");
        const graph::StageNode s = d->calibration_stage(n);
        CHECK(&graph::stage_kind_of(s.config) == d);
        CHECK_NOTHROW(n.reject_unknown_keys());
        std::set<std::string> documented;
        for (const auto& p : d->calibration_params) documented.insert(p.name);
        CHECK(n.keys_read() == documented);
        CHECK(d->resources->estimate(s, model).lut > 0);
    }
}
