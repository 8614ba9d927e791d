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

int Graph::channel_index(const std::string& name) const {
    for (std::size_t i = 0; i < channels.size(); ++i)
        if (channels[i].name == name) return (int)i;
    return -1;
}

}  // namespace hls4pc::graph
