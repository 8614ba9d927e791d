// The registry of stage kinds: one descriptor per graph::StageConfig alternative, in the
// variant's order, so that a config's kind is its alternative's index — no list of names
// to keep in step by hand.
#include <stdexcept>
#include <utility>

#include "graph/stage_kind.hpp"
#include "stages/stage_command.hpp"
#include "util/did_you_mean.hpp"

namespace hls4pc::graph {

namespace {

template <std::size_t... I>
std::vector<const StageKindDescriptor*> descriptors(std::index_sequence<I...>) {
    return {&descriptor_of<std::variant_alternative_t<I, StageConfig>>()...};
}

// A descriptor missing a piece is a programming error: found at the first use, naming it.
void check_complete(const StageKindDescriptor& d) {
    const std::pair<const char*, bool> pieces[] = {
        {"name", !d.name.empty()},
        {"summary", !d.summary.empty()},
        {"doc_page", !d.doc_page.empty()},
        {"latency model", d.latency != nullptr},
        {"resource model", d.resources != nullptr},
        {"kernel", d.make_kernel != nullptr},
        {"HLS export block", d.hls_defines != nullptr},
        {"HLS project stage", d.hls_stage != nullptr},
        {"calibration stage", d.calibration_stage != nullptr},
        {"stage command variants", d.stage_command != nullptr && !d.stage_command->empty()},
        {"ports", !d.inputs.empty() && !d.outputs.empty()},
        {"parameter docs", !d.params.empty()},
        {"calibrate parameter docs", !d.calibration_params.empty()},
    };
    for (const auto& [what, present] : pieces)
        if (!present) throw std::logic_error("stage kind '" + d.name + "': its descriptor has no " + what);
}

}  // namespace

const std::vector<const StageKindDescriptor*>& all_stage_kinds() {
    static const std::vector<const StageKindDescriptor*> kinds = [] {
        auto k = descriptors(std::make_index_sequence<std::variant_size_v<StageConfig>>{});
        for (std::size_t i = 0; i < k.size(); ++i) {
            check_complete(*k[i]);
            for (std::size_t j = 0; j < i; ++j)
                if (k[j]->name == k[i]->name)
                    throw std::logic_error("stage kind '" + k[i]->name + "' described twice");
        }
        return k;
    }();
    return kinds;
}

const StageKindDescriptor& stage_kind_of(const StageConfig& c) { return *all_stage_kinds()[c.index()]; }

const StageKindDescriptor* find_stage_kind(const std::string& name) {
    for (const auto* k : all_stage_kinds())
        if (k->name == name) return k;
    return nullptr;
}

const StageKindDescriptor& stage_kind(const std::string& name) {
    if (const auto* k = find_stage_kind(name)) return *k;
    throw std::logic_error("no stage kind '" + name + "' (known: " + stage_kind_names() + ")");
}

std::string stage_kind_hint(const std::string& typed) {
    std::vector<std::string> names;
    for (const auto* k : all_stage_kinds()) {
        names.push_back(k->name);
        if (k->stage_command)
            for (const auto& v : *k->stage_command) names.insert(names.end(), v.old_names.begin(), v.old_names.end());
    }
    return did_you_mean(typed, names);
}

std::string stage_kind_names() {
    std::string s;
    for (const auto* k : all_stage_kinds()) s += (s.empty() ? "" : ", ") + k->name;
    return s;
}

bool documents(const std::vector<ParamDoc>& params, const std::string& key) {
    for (const auto& p : params) {
        if (p.name == key) return true;
        const auto brace = p.name.find('{');
        if (brace == std::string::npos || key.rfind(p.name.substr(0, brace), 0) != 0) continue;
        const std::string stem = p.name.substr(0, brace);
        const std::string rest = p.name.substr(brace + 1, p.name.size() - brace - 2) + ",";
        for (std::size_t at = 0, comma; (comma = rest.find(',', at)) != std::string::npos; at = comma + 1)
            if (stem + rest.substr(at, comma - at) == key) return true;
    }
    return false;
}

const char* kind_name(const StageConfig& c) { return stage_kind_of(c).name.c_str(); }

}  // namespace hls4pc::graph
