#include "app/pipeline_options.hpp"

namespace hls4pc::app {

void add_schedule_options(CLI::App* cmd, session::PipelineOptions& o) {
    cmd->add_option("--schedule", o.schedule,
                    "where cycles come from, every stage: ideal (spec section 8), as-written (the library's loops as "
                    "--hls-tool builds them), report (the hw config's synthesis reports; as-written where none); "
                    "default: the hw config's (as-written)")
        ->check(CLI::IsMember({"ideal", "as-written", "report"}));
    cmd->add_option("--hls-tool", o.hls_tool,
                    "the tool whose scheduling the as-written loops follow (default: the hw config's, vivado-hls-2019.2)")
        ->check(CLI::IsMember({"vivado-hls-2019.2", "vitis-hls-2022.2"}));
    cmd->add_flag("--library-strict", o.library_strict,
                  "refuse a configuration the published library cannot build as written (the hw config's "
                  "`library: strict`: no requant stages inserted, every inexpressible stage named; "
                  "docs/library-compat.md)");
}

void add_pipeline_options(CLI::App* cmd, session::PipelineOptions& o) {
    cmd->add_option("--model", o.model, "model topology (YAML/JSON; default: the hw config's model)");
    cmd->add_option("--hw", o.hw, "hardware config (default: hw_config/zc706_pointmlp_lite.yaml)");
    cmd->add_option("--weights", o.weights,
                    "trained weights (HDF5, docs/weights-format.md); default: for PointMLP-Lite on the bundled "
                    "data/procedural40 the weights trained on it, otherwise seeded random (--weight-seed), which "
                    "classify real data at chance");
    cmd->add_option("--weight-seed", o.weight_seed, "seed of the random weights used when no weights file is given")
        ->capture_default_str();
    cmd->add_option("--resource-model", o.resource_model, "resource coefficients (default hw_config/resource_model.yaml)");
    cmd->add_option("--devices", o.devices, "device table (default hw_config/devices.yaml)");
    add_schedule_options(cmd, o);
    cmd->add_flag("--skip-connections", o.skip_connections,
                  "residual adds in every block (the authors' deployment has none)");
}

}  // namespace hls4pc::app
