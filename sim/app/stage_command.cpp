// `hls4pc-sim stage KIND [--variant V]`: one bit-exact kernel on dumped streams
// (docs/stage-command.md). The kinds and their variants are the descriptors'
// (graph/stage_kind.hpp); the names `stage` took before variants existed are aliases.
#include <iostream>
#include <spdlog/spdlog.h>

#include "app/command.hpp"
#include "fixed/hex_dump.hpp"
#include "graph/stage_kind.hpp"
#include "stages/stage_command.hpp"
#include "util/error.hpp"

namespace hls4pc::app {

namespace {

struct StageOptions {
    std::string kind;
    std::string variant;
    stages::StagePaths paths;
    std::string params;
    bool list = false;
};

struct ChosenVariant {
    const graph::StageKindDescriptor* kind = nullptr;
    const stages::StageCommandVariant* variant = nullptr;
};

// KIND [--variant V], or an old name ("mvau-fc" = mvau --variant fc).
ChosenVariant choose(const StageOptions& o) {
    ChosenVariant c;
    c.kind = graph::find_stage_kind(o.kind);
    if (c.kind) {
        const auto& variants = *c.kind->stage_command;
        if (o.variant.empty()) {
            c.variant = &variants.front();
            return c;
        }
        std::string names;
        for (const auto& v : variants) {
            names += (names.empty() ? "" : ", ") + v.variant;
            if (v.variant == o.variant) c.variant = &v;
        }
        if (!c.variant) throw_bad_value("stage " + o.kind + " --variant", o.variant, "one of " + names);
        return c;
    }
    for (const auto* k : graph::all_stage_kinds())
        for (const auto& v : *k->stage_command)
            for (const auto& old : v.old_names)
                if (old == o.kind) {
                    if (!o.variant.empty())
                        throw InputError("stage " + o.kind + ": --variant goes with a kind (" + k->name +
                                         "), not with the old name '" + old + "' (= " + k->name + " --variant " +
                                         v.variant + ")");
                    return {k, &v};
                }
    throw_bad_value("stage KIND", o.kind,
                    "one of " + graph::stage_kind_names() + " (see 'hls4pc-sim stage --list')" + graph::stage_kind_hint(o.kind));
}

void require_path(const std::string& value, const char* flag, const std::string& kind) {
    if (value.empty()) throw InputError(std::string("stage ") + kind + ": " + flag + " is required for this kind");
}

void list_kinds() {
    for (const auto* k : graph::all_stage_kinds())
        for (const auto& v : *k->stage_command) {
            std::string old;
            for (const auto& n : v.old_names) old += (old.empty() ? " (was: " : ", ") + n;
            if (!old.empty()) old += ")";
            std::cout << k->name << " --variant " << v.variant << (&v == &k->stage_command->front() ? " (default)" : "")
                      << "\t" << v.summary << old << "\n";
        }
}

int run_stage(const StageOptions& o) {
    if (o.list) {
        list_kinds();
        return 0;
    }
    const ChosenVariant chosen = choose(o);
    const stages::StageCommandVariant& v = *chosen.variant;
    const std::string name = o.kind;
    require_path(o.params, "--params", name);
    if (v.needs_in) require_path(o.paths.in, "--in", name);
    require_path(o.paths.out, "--out", name);
    if (v.needs_in2) require_path(o.paths.in2, "--in2", name);
    if (v.needs_weights) {
        require_path(o.paths.weights, "--weights", name);
        require_path(o.paths.bias, "--bias", name);
    }
    if (v.has_out2) require_path(o.paths.out2, "--out2", name);
    stages::StageParams params = stages::StageParams::load(o.params);
    stages::StageOutputs result;
    try {
        result = v.run(params, o.paths);
    } catch (const InputError& e) {
        // The kernels' own checks (validate()) name the parameter and value but not the file
        // they came from: name the kind and the parameter file where a message names no file.
        const std::string msg = e.what();
        bool names_a_file = false;
        for (const std::string* p : {&o.params, &o.paths.in, &o.paths.in2, &o.paths.weights, &o.paths.bias})
            if (!p->empty() && msg.find(*p) != std::string::npos) names_a_file = true;
        if (names_a_file) throw;
        throw InputError("stage " + name + " (" + o.params + "): " + msg);
    }
    // The descriptor documents every key (`info`, docs/stages): a key read but not listed
    // there is a descriptor out of date, found by the first run that reads it.
    for (const auto& key : params.keys_read())
        if (!graph::documents(chosen.kind->params, key))
            throw std::logic_error("stage kind '" + chosen.kind->name + "' reads parameter '" + key +
                                   "', which its descriptor does not document");
    fx::write_hex_dump(o.paths.out, result.out);
    if (v.has_out2) fx::write_hex_dump(o.paths.out2, result.out2);
    std::cout << name << ": " << result.frames << " frame(s), " << result.out.size() << " words -> " << o.paths.out;
    if (v.has_out2) std::cout << ", " << result.out2.size() << " words -> " << o.paths.out2;
    std::cout << "\n";
    for (const auto& c : result.overflows) {
        std::cout << "  overflows in " << c.conversion << ": " << c.count << "\n";
        if (c.count) spdlog::warn("{}: {} value(s) overflowed in the {} conversion", name, c.count, c.conversion);
    }
    return 0;
}

}  // namespace

void add_stage_command(CLI::App& parent, CommandRun& run) {
    auto o = std::make_shared<StageOptions>();
    CLI::App* cmd = parent.add_subcommand("stage", "run one bit-exact stage kernel on dumped streams");
    cmd->add_option("kind", o->kind, "stage kind (see --list; 'hls4pc-sim info KIND' for its parameters)");
    cmd->add_option("--variant", o->variant, "the kind's variant (see --list; default: the kind's first)");
    cmd->add_flag("--list", o->list, "list the stage kinds and their variants");
    cmd->add_option("--params", o->params, "JSON object of the library's template parameters");
    cmd->add_option("--in", o->paths.in, "input stream dump");
    cmd->add_option("--in2", o->paths.in2, "second input stream (add: operand b; grouper: features)");
    cmd->add_option("--weights", o->paths.weights, "weight memory, one value a line, [PE][SIMD][tile] order");
    cmd->add_option("--bias", o->paths.bias, "bias memory, one value a line, [PE][NF] order");
    cmd->add_option("--out", o->paths.out, "output stream dump");
    cmd->add_option("--out2", o->paths.out2, "second output stream (grouper: new xyz; split: the copy)");
    cmd->callback([&run, o] {
        run = [o] {
            if (!o->list && o->kind.empty()) throw InputError("stage: KIND is required (see 'hls4pc-sim stage --list')");
            return run_stage(*o);
        };
    });
}

}  // namespace hls4pc::app
