// `hls4pc-sim stage KIND`: one bit-exact kernel on dumped streams (docs/stage-command.md).
#include <iostream>
#include <spdlog/spdlog.h>

#include "app/command.hpp"
#include "app/stage/stage_kind.hpp"
#include "fixed/hex_dump.hpp"
#include "util/error.hpp"

namespace hls4pc::app {

namespace {

const std::vector<stage::StageKind>& all_kinds() {
    static const std::vector<stage::StageKind> kinds = [] {
        std::vector<stage::StageKind> k;
        stage::add_arith_stage_kinds(k);
        stage::add_sampling_stage_kinds(k);
        return k;
    }();
    return kinds;
}

struct StageOptions {
    std::string kind;
    stage::StagePaths paths;
    std::string params;
    bool list = false;
};

void require_path(const std::string& value, const char* flag, const std::string& kind) {
    if (value.empty()) throw InputError(std::string("stage ") + kind + ": " + flag + " is required for this kind");
}

int run_stage(const StageOptions& o) {
    if (o.list) {
        for (const auto& k : all_kinds()) std::cout << k.name << "\t" << k.summary << "\n";
        return 0;
    }
    const stage::StageKind* kind = nullptr;
    std::string names;
    for (const auto& k : all_kinds()) {
        names += (names.empty() ? "" : ", ") + k.name;
        if (k.name == o.kind) kind = &k;
    }
    if (!kind) throw_bad_value("stage KIND", o.kind, "one of " + names);
    require_path(o.params, "--params", o.kind);
    if (kind->needs_in) require_path(o.paths.in, "--in", o.kind);
    require_path(o.paths.out, "--out", o.kind);
    if (kind->needs_in2) require_path(o.paths.in2, "--in2", o.kind);
    if (kind->needs_weights) {
        require_path(o.paths.weights, "--weights", o.kind);
        require_path(o.paths.bias, "--bias", o.kind);
    }
    if (kind->has_out2) require_path(o.paths.out2, "--out2", o.kind);
    stage::StageParams params = stage::StageParams::load(o.params);
    stage::StageOutputs result;
    try {
        result = kind->run(params, o.paths);
    } catch (const InputError& e) {
        // The kernels' own checks (validate()) name the parameter and value but not the file
        // they came from: name the kind and the parameter file where a message names no file.
        const std::string msg = e.what();
        bool names_a_file = false;
        for (const std::string* p : {&o.params, &o.paths.in, &o.paths.in2, &o.paths.weights, &o.paths.bias})
            if (!p->empty() && msg.find(*p) != std::string::npos) names_a_file = true;
        if (names_a_file) throw;
        throw InputError("stage " + o.kind + " (" + o.params + "): " + msg);
    }
    fx::write_hex_dump(o.paths.out, result.out);
    if (kind->has_out2) fx::write_hex_dump(o.paths.out2, result.out2);
    std::cout << o.kind << ": " << result.frames << " frame(s), " << result.out.size() << " words -> " << o.paths.out;
    if (kind->has_out2) std::cout << ", " << result.out2.size() << " words -> " << o.paths.out2;
    std::cout << "\n";
    for (const auto& c : result.overflows) {
        std::cout << "  overflows in " << c.conversion << ": " << c.count << "\n";
        if (c.count) spdlog::warn("{}: {} value(s) overflowed in the {} conversion", o.kind, c.count, c.conversion);
    }
    return 0;
}

}  // namespace

void add_stage_command(CLI::App& parent, CommandRun& run) {
    auto o = std::make_shared<StageOptions>();
    CLI::App* cmd = parent.add_subcommand("stage", "run one bit-exact stage kernel on dumped streams");
    cmd->add_option("kind", o->kind, "stage kind (see --list)");
    cmd->add_flag("--list", o->list, "list the stage kinds");
    cmd->add_option("--params", o->params, "JSON object of the library's template parameters");
    cmd->add_option("--in", o->paths.in, "input stream dump");
    cmd->add_option("--in2", o->paths.in2, "second input stream (add: operand b; grouper: features)");
    cmd->add_option("--weights", o->paths.weights, "weight memory, one value a line, [PE][SIMD][tile] order");
    cmd->add_option("--bias", o->paths.bias, "bias memory, one value a line, [PE][NF] order");
    cmd->add_option("--out", o->paths.out, "output stream dump");
    cmd->add_option("--out2", o->paths.out2, "second output stream (grouper: new xyz)");
    cmd->callback([&run, o] {
        run = [o] {
            if (!o->list && o->kind.empty()) throw InputError("stage: KIND is required (see 'hls4pc-sim stage --list')");
            return run_stage(*o);
        };
    });
}

}  // namespace hls4pc::app
