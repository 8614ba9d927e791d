#include "graph/model_spec.hpp"

#include <cmath>

#include "io/yaml_config.hpp"
#include "util/error.hpp"

namespace hls4pc::graph {

double ModelSpec::macs_per_frame() const {
    double macs = (double)points * 3 * embedding;
    int width = embedding;
    for (const auto& s : stages) {
        const int out = width * s.expansion;
        const int mid = (int)std::lround(out * res_expansion);
        const double grouped = (double)s.groups * s.neighbours;
        macs += grouped * (2.0 * width) * out;                              // transfer
        macs += s.pre_blocks * grouped * 2.0 * out * mid;                    // net1 + net2
        macs += s.pos_blocks * (double)s.groups * 2.0 * out * mid;
        width = out;
    }
    int in = width;
    for (int h : classifier) {
        macs += (double)in * h;
        in = h;
    }
    macs += (double)in * classes;
    return macs;
}

std::string embed_layer() { return "embed"; }

std::string transfer_layer(const ModelStageSpec& st) { return st.name + ".transfer"; }

std::string block_name(const ModelStageSpec& st, BlockPlace place, int b) {
    return st.name + (place == BlockPlace::Pre ? ".pre" : ".pos") + std::to_string(b);
}

std::string block_layer(const ModelStageSpec& st, BlockPlace place, int b, int net) {
    return block_name(st, place, b) + ".net" + std::to_string(net);
}

std::string fc_layer(std::size_t i) { return "fc" + std::to_string(i); }

std::vector<std::string> mvau_layer_names(const ModelSpec& m) {
    std::vector<std::string> v{embed_layer()};
    for (const auto& st : m.stages) {
        v.push_back(transfer_layer(st));
        for (const BlockPlace place : {BlockPlace::Pre, BlockPlace::Pos})
            for (int b = 0; b < (place == BlockPlace::Pre ? st.pre_blocks : st.pos_blocks); ++b)
                for (int net : {1, 2}) v.push_back(block_layer(st, place, b, net));
    }
    for (std::size_t i = 1; i <= m.classifier.size() + 1; ++i) v.push_back(fc_layer(i));
    return v;
}

ModelSpec load_model_spec(const std::string& path) {
    io::ConfigNode root = io::ConfigNode::load(path);
    ModelSpec m;
    m.file = path;
    m.name = root.text("name", m.name);
    m.points = (int)root.integer("points", 1, 65536);
    m.classes = (int)root.integer("classes", 40, 2, 255);
    m.sampling = root.choice("sampling", m.sampling, {"urs", "fps"});
    m.fps_start = (int)root.integer("fps_start", 0, 0, m.points - 1);
    m.knn_sort = root.choice("knn_sort", m.knn_sort, {"selection", "insertion"});
    m.normalization = root.choice("normalization", m.normalization, {"none", "anchor"});
    m.skip_connections = root.boolean("skip_connections", m.skip_connections);
    m.res_expansion = root.number("res_expansion", m.res_expansion, 1.0 / 64, 16.0);
    m.embedding = (int)root.integer("embedding", 1, 4096);
    auto stages = root.child("stages");
    int previous_points = m.points;
    int width = m.embedding;
    for (auto& s : stages.items()) {
        ModelStageSpec st;
        st.name = s.text("name");
        st.groups = (int)s.integer("groups", 1, previous_points);
        st.neighbours = (int)s.integer("neighbours", 1, previous_points);
        st.expansion = (int)s.integer("expansion", 1, 1, 16);
        st.pre_blocks = (int)s.integer("pre_blocks", 1, 0, 16);
        st.pos_blocks = (int)s.integer("pos_blocks", 1, 0, 16);
        s.reject_unknown_keys();
        for (const auto& other : m.stages)
            if (other.name == st.name) s.fail("name", st.name, "a name no other stage has");
        const int out = width * st.expansion;
        const double mid = out * m.res_expansion;
        if (mid < 1 || std::abs(mid - std::lround(mid)) > 1e-9)
            s.fail("expansion", std::to_string(st.expansion),
                   "a width (" + std::to_string(out) + ") that res_expansion " + std::to_string(m.res_expansion) +
                       " maps to a whole number of channels");
        width = out;
        previous_points = st.groups;
        m.stages.push_back(st);
    }
    if (m.stages.empty()) stages.fail("", "[]", "at least one stage");
    m.classifier.clear();
    for (long long h : root.integers("classifier", 1, 65536)) m.classifier.push_back((int)h);
    if (auto pub = root.optional_child("published")) {
        m.published.oa_float = pub->number("oa_float", -1, 0, 1);
        m.published.oa_fixed = pub->number("oa_fixed", -1, 0, 1);
        m.published.data = pub->text("data");
        if (!m.published.known()) pub->fail("oa_float", "(none)", "oa_float or oa_fixed (a fraction, 0..1)");
        pub->reject_unknown_keys();
    }
    root.reject_unknown_keys();
    return m;
}

}  // namespace hls4pc::graph
