// A stage kind, described in one place: its one canonical name, its documentation
// (parameters, ports, counters) and every piece the layers need — the kernel the
// functional path and SystemC share, the latency model SystemC and `estimate` share, the
// resource model with its coefficient schema, the HLS export block, the `stage` command's
// variants and the calibrate parameters. One descriptor per alternative of
// graph::StageConfig, defined in sim/stages/<kind>.cpp; every registry (latency models,
// resource models, kernels, export, `stage`, `info`, calibrate, docs) is derived from them.
//
// This header only forward-declares the pieces' types, so that the lower layers (timing,
// resources, functional, export) can find a kind's piece through its descriptor without
// depending on the layers above; the descriptors themselves (sim/stages/) see every layer.
#pragma once

#include <memory>
#include <string>
#include <vector>

#include "graph/graph.hpp"

namespace hls4pc {
namespace io {
class ConfigNode;
}
namespace timing {
class LatencyModel;
}
namespace resources {
class ResourceModelOf;
}
namespace functional {
class StageKernel;
}
namespace hls {
class Defines;
class StageEmitter;
}
namespace stages {
struct StageCommandVariant;
}

namespace graph {

// A parameter of the kind: a field of its config, spelt as the library's template
// parameter (the `stage` command's --params key, the HLS export's macro).
struct ParamDoc {
    std::string name;           // the `stage` command's key ("IFMChannels")
    std::string type;           // "int", "format", "bool", "choice (a|b)"
    std::string default_value;  // "" = required
    std::string doc;
};

struct PortDoc {
    std::string name;  // "in0", "out1"
    std::string doc;   // what a word carries: lanes, format, order
};

// A counter a stage keeps (StageCounters): overflow counts by conversion name, hazards.
struct StatisticDoc {
    std::string name;  // the conversion or hazard name the kernel counts under ("output")
    std::string unit;  // "values", "slots"
    std::string doc;
};

// What a kind says of itself: `info KIND` and docs/stages/<kind>.md print it.
struct StageKindDocs {
    std::string name;        // the one spelling: graph, reports, hw config latency keys, `stage`, docs
    std::string summary;     // one line
    std::string library;     // the HLS library function(s) it models
    std::string doc_page;    // docs/stages/<name>.md
    std::vector<std::string> aliases;  // other spellings accepted on input (library function prefixes)
    std::vector<ParamDoc> params;
    std::vector<PortDoc> inputs, outputs;
    std::vector<StatisticDoc> statistics;
    // calibrate's parameters of a report's stage (a sidecar's keys, docs/calibrate.md).
    std::vector<ParamDoc> calibration_params;
};

struct StageKindDescriptor : StageKindDocs {
    const timing::LatencyModel* latency = nullptr;
    const resources::ResourceModelOf* resources = nullptr;
    std::unique_ptr<functional::StageKernel> (*make_kernel)(const StageNode&) = nullptr;
    // The `#define` block of export-hls' config.h (dimensions, folds, formats).
    void (*hls_defines)(hls::Defines&, const StageNode&) = nullptr;
    // Its stage function in export-hls --project (export/hls_stage_emitter.hpp): the library
    // kernel(s) or glue that build it; throws InputError for what the library cannot build.
    void (*hls_stage)(hls::StageEmitter&, const StageNode&) = nullptr;
    // A stage built from calibrate's parameters (a sidecar YAML or module-name tokens;
    // docs/calibrate.md); the caller rejects the keys it did not read.
    StageNode (*calibration_stage)(io::ConfigNode&) = nullptr;
    // `stage KIND [--variant V]`: the first is the default variant.
    const std::vector<stages::StageCommandVariant>* stage_command = nullptr;
};

// Every kind, in the order of graph::StageConfig's alternatives.
const std::vector<const StageKindDescriptor*>& all_stage_kinds();
// The kind of a config (by its variant alternative).
const StageKindDescriptor& stage_kind_of(const StageConfig& c);
// By canonical name; nullptr when unknown.
const StageKindDescriptor* find_stage_kind(const std::string& name);
// By canonical name; std::logic_error when unknown (a programming error, not input).
const StageKindDescriptor& stage_kind(const std::string& name);
// The canonical names, ", "-joined (error messages).
std::string stage_kind_names();
// "; did you mean 'mvau'?" for a near miss of a kind's name (or an old name), else "".
std::string stage_kind_hint(const std::string& typed);
// Whether `params` lists `key`: by name, or a group "Input{Precision,IntPrecision}" standing
// for each of its spellings. A reader that asks for a key its kind does not document is a
// descriptor out of date (`stage` and calibrate check after each read).
bool documents(const std::vector<ParamDoc>& params, const std::string& key);

// One descriptor per StageConfig alternative, defined in sim/stages/<kind>.cpp: a config
// type without one fails to link.
template <class Config>
const StageKindDescriptor& descriptor_of();

}  // namespace graph
}  // namespace hls4pc
