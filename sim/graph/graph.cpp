#include "graph/graph.hpp"

namespace hls4pc::graph {

double Graph::macs_per_frame() const {
    double m = 0;
    for (const auto& s : stages) m += s.macs_per_frame;
    return m;
}

int Graph::stage_index(const std::string& name) const {
    for (std::size_t i = 0; i < stages.size(); ++i)
        if (stages[i].name == name) return (int)i;
    return -1;
}

int Graph::layer_output_stage(int mvau) const {
    const StageNode& m = stages.at((std::size_t)mvau);
    if (m.outputs.empty() || m.outputs[0] < 0) return mvau;
    const int next = channels[(std::size_t)m.outputs[0]].consumer;
    if (next >= 0 && std::holds_alternative<kernels::RequantConfig>(stages[(std::size_t)next].config) &&
        stages[(std::size_t)next].layer == m.layer) return next;
    return mvau;
}

int Graph::channel_index(const std::string& name) const {
    for (std::size_t i = 0; i < channels.size(); ++i)
        if (channels[i].name == name) return (int)i;
    return -1;
}

}  // namespace hls4pc::graph
