// hw_config/zc706_fit.yaml: fold finds it from hw_config/zc706_fit_base.yaml (the command in
// its header), and it fits the ZC706 within 80% of every resource by the model, with the
// hw config's formats and with the bundled weights' (their requant stages included).
#include <catch2/catch.hpp>

#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include "graph/builder.hpp"
#include "graph/hw_spec.hpp"
#include "graph/model_spec.hpp"
#include "io/weights_file.hpp"
#include "resources/resource_estimate.hpp"
#include "support/run_cli.hpp"
#include "support/scratch.hpp"
#include "timing/estimate.hpp"

using namespace hls4pc;

namespace {

const std::string kSource = HLS4PC_SOURCE_DIR;

// The YAML lines that say something: comments and the `base:` line (a path, relative in the
// repository) left out, trailing comments cut.
std::vector<std::string> content_lines(const std::string& path) {
    std::ifstream in(path);
    std::vector<std::string> out;
    std::string line;
    while (std::getline(in, line)) {
        const auto hash = line.find('#');
        if (hash != std::string::npos) line.erase(hash);
        while (!line.empty() && line.back() == ' ') line.pop_back();
        if (line.empty() || line.rfind("base:", 0) == 0) continue;
        out.push_back(line);
    }
    return out;
}

}  // namespace

TEST_CASE("zc706_fit.yaml: fold finds it, and it fits the ZC706 within 80% by the model", "[dse][fold][fit]") {
    const std::string fit = kSource + "/hw_config/zc706_fit.yaml";
    const std::string weights = kSource + "/data/procedural40/pointmlp_lite_w8a8.h5";
    testsupport::ScratchDir dir("zc706-fit");
    const std::string out = dir.file("fit.yaml");
    const auto r = testsupport::run_cli("fold --hw " + testsupport::shell_word(kSource + "/hw_config/zc706_fit_base.yaml") +
                                        " --weights " + testsupport::shell_word(weights) +
                                        " --target-sps 95 --allow-dsp --out " + testsupport::shell_word(out));
    INFO(r.err);
    REQUIRE(r.exit_code == 0);
    CHECK(r.out.find("TARGET MET") != std::string::npos);
    CHECK(content_lines(out) == content_lines(fit));
    {
        std::ifstream in(fit);
        std::stringstream ss;
        ss << in.rdbuf();
        CHECK(ss.str().find("\nbase: \"zc706_fit_base.yaml\"\n") != std::string::npos);  // valid in any clone
    }

    const graph::HwSpec hw = graph::load_hw_spec(fit);
    const graph::ModelSpec model = graph::load_model_spec(kSource + "/models/pointmlp_lite.yaml");
    const resources::ResourceModel m = resources::load_resource_model(resources::default_resource_model_path());
    const auto devices = resources::load_devices(resources::default_devices_path());
    const io::WeightsFile wf = io::load_weights_file(weights);
    for (const io::WeightsFile* w : {static_cast<const io::WeightsFile*>(nullptr), &wf}) {
        INFO((w ? "bundled weights' formats" : "the hw config's formats"));
        graph::BuildOptions b;
        b.with_weights = false;
        b.weights_file = w;
        const graph::Graph g = graph::build_graph(model, hw, b);
        const timing::Estimate t = timing::estimate(g);
        CHECK(t.samples_per_second() >= 95.0);
        const auto e = resources::estimate_resources(g, t.fifo_depths, m, resources::find_device(devices, "zc706"));
        for (std::size_t i = 0; i < resources::Resources::kCount; ++i) {
            INFO(resources::Resources::kNames[i] << ": " << e.total[i] << " of " << e.device.capacity()[i]);
            CHECK(e.utilisation[i] <= 0.8);
        }
        CHECK(e.fits == "yes");  // the band's high end fits the device (100%)
    }
}
