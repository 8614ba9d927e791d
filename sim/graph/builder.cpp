#include "graph/builder.hpp"

#include <algorithm>
#include <cmath>
#include <set>

#include "fixed/library_modes.hpp"
#include "fixed/quantize.hpp"
#include "kernels/arith_common.hpp"
#include "util/did_you_mean.hpp"
#include "util/error.hpp"

namespace hls4pc::graph {

namespace {

// A stream being built: where it comes from and what it carries.
struct Stream {
    int stage = -1;  // producer, -1 = the input source
    int port = 0;
    int lanes = 1;
    fx::Format format;
    int channels = 1;
    std::uint64_t pixels = 0;
};

class Builder {
public:
    Builder(const ModelSpec& m, const HwSpec& h, const BuildOptions& o) : m_(m), h_(h), o_(o) {
        if (!o_.weights) o_.weights = seeded_random_weights(o_.seed);
        skip_ = o.skip_connections.value_or(m.skip_connections);
        if (o_.weights_file && o_.weights_file->point_format) point_ = *o_.weights_file->point_format;
        else point_ = h.point;
    }

    Graph build();

private:
    int add_stage(StageNode node) {
        node.latency = h_.latency_for(node.kind(), node.name);
        g_.stages.push_back(std::move(node));
        return (int)g_.stages.size() - 1;
    }
    // Connects `s` to input `port` of `consumer` (-1: the sink).
    int consume(const Stream& s, int consumer, int port) {
        Channel c;
        const std::string from = s.stage < 0 ? "input" : g_.stages[s.stage].name;
        const std::string to = consumer < 0 ? "output" : g_.stages[consumer].name;
        c.name = from + (s.stage >= 0 && g_.stages[s.stage].outputs.size() > 1 ? ":" + std::to_string(s.port) : "") +
                 "->" + to + (consumer >= 0 && port > 0 ? ":" + std::to_string(port) : "");
        c.producer = s.stage;
        c.producer_port = s.port;
        c.consumer = consumer;
        c.consumer_port = port;
        c.lanes = s.lanes;
        c.format = s.format;
        c.values_per_token = s.channels;
        c.words_per_token = s.channels / s.lanes;
        c.tokens_per_frame = s.pixels;
        g_.channels.push_back(c);
        const int id = (int)g_.channels.size() - 1;
        if (s.stage >= 0) g_.stages[s.stage].outputs[s.port] = id;
        else g_.input_channel = id;
        if (consumer >= 0) g_.stages[consumer].inputs[port] = id;
        else g_.output_channel = id;
        return id;
    }
    StageNode node(const std::string& name, const std::string& layer, StageConfig cfg, int ins, int outs,
                   std::uint64_t pixels_in, std::uint64_t pixels_out) {
        StageNode n;
        n.name = name;
        n.layer = layer;
        n.config = std::move(cfg);
        n.inputs.assign(ins, kNoChannel);
        n.outputs.assign(outs, kNoChannel);
        n.pixels_in = pixels_in;
        n.pixels_out = pixels_out;
        return n;
    }

    Stream to_lanes(const Stream& s, int lanes, const std::string& consumer) {
        if (s.lanes == lanes) return s;
        kernels::DwcConfig d;
        d.channels = s.channels;
        d.in_lanes = s.lanes;
        d.out_lanes = lanes;
        d.format = s.format;
        d.validate(consumer + ".dwc");
        const int id = add_stage(node(consumer + ".dwc", "", d, 1, 1, s.pixels, s.pixels));
        consume(s, id, 0);
        return Stream{id, 0, lanes, s.format, s.channels, s.pixels};
    }

    std::pair<Stream, Stream> split(const Stream& s, const std::string& name) {
        SplitConfig c{s.channels, s.lanes, s.format};
        const int id = add_stage(node(name, "", c, 1, 2, s.pixels, s.pixels));
        consume(s, id, 0);
        return {Stream{id, 0, s.lanes, s.format, s.channels, s.pixels},
                Stream{id, 1, s.lanes, s.format, s.channels, s.pixels}};
    }

    Stream mvau(const Stream& in_stream, const std::string& layer, int out_channels, kernels::MvauVariant variant,
                const fx::Format& default_output);
    Stream requant(const Stream& acc, const std::string& layer, const fx::Format& wanted);
    Stream relu(const Stream& s, const std::string& layer, const std::string& name);
    Stream block(const Stream& in, const ModelStageSpec& st, BlockPlace place, int b, int width);
    std::pair<Stream, Stream> grouper(const Stream& xyz, const Stream& features, const ModelStageSpec& st, int width);

    void finish_checks();
    // A PE/SIMD/relu_simd of the hw config that does not divide its channels: named with its
    // file and field, and the values that would.
    void check_lanes(const std::string& layer, const char* key, int lanes, int channels, const char* what) const;

    const ModelSpec& m_;
    const HwSpec& h_;
    BuildOptions o_;
    bool skip_ = false;
    fx::Format point_;
    Graph g_;
    std::set<std::string> layers_seen_;
};

Stream Builder::mvau(const Stream& in_stream, const std::string& layer, int out_channels,
                     kernels::MvauVariant variant, const fx::Format& default_output) {
    layers_seen_.insert(layer);
    const LayerFolding& f = h_.folding(layer);
    kernels::MvauConfig c = variant == kernels::MvauVariant::Fc
                                ? kernels::MvauConfig::fc(in_stream.channels, out_channels, f.pe, f.simd)
                                : kernels::MvauConfig::conv(in_stream.channels, out_channels, f.pe, f.simd);
    check_lanes(layer, "pe", f.pe, out_channels, "output");
    check_lanes(layer, "simd", f.simd, in_stream.channels, "input");
    c.validate(layer);
    const std::string where = h_.file + ": layer '" + layer + "'";
    if (f.formats.input && f.formats.input->str() != in_stream.format.str())
        throw InputError(where + ": input format " + f.formats.input->str() +
                         " differs from the format of the stream that feeds it, " + in_stream.format.str() +
                         " (streams carry raw bits: the formats must be the same)");
    const io::LayerWeights* file_layer = nullptr;
    if (o_.weights_file) {
        auto it = o_.weights_file->layers.find(layer);
        if (it == o_.weights_file->layers.end())
            throw InputError(o_.weights_file->file + ": no weights for layer '" + layer + "' of model '" + m_.name +
                             "' (" + m_.file + ")");
        file_layer = &it->second;
        if (file_layer->out_channels != c.out_channels || file_layer->in_channels != c.in_channels)
            throw InputError(o_.weights_file->file + ": /layers/" + layer + "/weight is [" +
                             std::to_string(file_layer->out_channels) + ", " + std::to_string(file_layer->in_channels) +
                             "], the model's layer is [" + std::to_string(c.out_channels) + ", " +
                             std::to_string(c.in_channels) + "] (C_out, C_in)");
        if (file_layer->input_format && file_layer->input_format->str() != in_stream.format.str())
            throw InputError(o_.weights_file->file + ": /layers/" + layer + " input_format " +
                             file_layer->input_format->str() + " differs from the format of the stream that feeds it, " +
                             in_stream.format.str() + " (the previous layer's output_format, or the point format)");
    }
    // A format: the hardware config's explicit layer entry, the weights file's, the default.
    auto pick = [&](const std::optional<fx::Format>& hw_layer, const std::optional<fx::Format>& file,
                    const char* what) -> std::optional<fx::Format> {
        if (hw_layer && file && hw_layer->str() != file->str())
            throw InputError(where + ": formats." + what + " " + hw_layer->str() + " disagrees with the weights file's " +
                             file->str() + " (" + o_.weights_file->file + ")");
        return hw_layer ? hw_layer : file;
    };
    c.input = in_stream.format;
    c.weight = pick(f.formats.weight, file_layer ? std::optional<fx::Format>(file_layer->weight_format) : std::nullopt,
                    "weight").value_or(h_.weight);
    c.bias = pick(f.formats.bias, file_layer ? std::optional<fx::Format>(file_layer->bias_format) : std::nullopt, "bias")
                 .value_or(h_.bias);
    const auto mul = pick(f.formats.mul, file_layer ? file_layer->mul_format : std::nullopt, "mul");
    const auto acc = pick(f.formats.acc, file_layer ? file_layer->acc_format : std::nullopt, "acc");
    const auto out = pick(f.formats.output, file_layer ? file_layer->output_format : std::nullopt, "output");
    if (mul) {
        c.mul = *mul;
    } else if (h_.mul) {
        c.mul = *h_.mul;
    } else {
        const int w = c.input.width + c.weight.width;
        if (w > 64)
            throw InputError(where + ": the exact product of " + c.input.str() + " and " + c.weight.str() +
                             " needs " + std::to_string(w) + " bits, more than 64: give formats.mul");
        c.mul = fx::Format::make(w, c.input.int_bits + c.weight.int_bits, c.input.is_signed || c.weight.is_signed,
                                 fx::Quant::RND_ZERO, fx::Overflow::WRAP);
    }
    if (acc) {
        c.acc = *acc;
    } else {
        if (h_.acc_width < c.mul.width)
            throw InputError(h_.file + ": field 'formats.acc_width': got '" + std::to_string(h_.acc_width) +
                             "', expected at least the " + std::to_string(c.mul.width) + " bits of layer '" + layer +
                             "' products (" + c.mul.str() + ")");
        c.acc = fx::Format::make(h_.acc_width, h_.acc_width - c.mul.frac_bits(), true, fx::Quant::RND_ZERO,
                                 fx::Overflow::WRAP);
    }
    c.output = out.value_or(default_output);
    if (c.acc.width < c.mul.width)
        throw InputError(where + ": accumulator " + c.acc.str() + " is narrower than its products " + c.mul.str());
    // The library's Output_t converts with RND_ZERO/WRAP only: where the wanted modes would
    // give other bits, the MVAU emits its accumulator (Q_Out the identity; typed as the
    // library types it) and a requant stage converts (docs/library-compat.md).
    const fx::Format wanted = c.output;
    const bool requantize =
        h_.library == LibraryMode::Requant &&
        !fx::library_modes_suffice(wanted, fx::conversion_rounds(c.acc, wanted), fx::conversion_overflows(c.acc, wanted));
    if (requantize)
        c.output = fx::Format::make(c.acc.width, c.acc.int_bits, c.acc.is_signed, fx::Quant::RND_ZERO, fx::Overflow::WRAP);
    const Stream in = to_lanes(in_stream, c.simd, layer);
    std::shared_ptr<const kernels::MvauWeights> weights;
    if (!o_.with_weights) {
        // timing / resources only
    } else if (file_layer) {
        try {
            weights = std::make_shared<const kernels::MvauWeights>(
                kernels::mvau_pack_weights(c, file_layer->weight, file_layer->bias));
        } catch (const InputError& e) {
            throw InputError(o_.weights_file->file + ": /layers/" + layer + ": " + e.what());
        }
    } else {
        weights = o_.weights(layer, c);
    }
    const int id = add_stage(node(layer, layer, c, 1, 1, in.pixels, in.pixels));
    StageNode& n = g_.stages[id];
    n.weights = std::move(weights);
    n.macs_per_frame = (double)in.pixels * c.in_channels * c.out_channels;
    n.res_type = f.res_type;
    n.ram_style = f.ram_style;
    consume(in, id, 0);
    const Stream mvau_out{id, 0, c.pe, c.output, out_channels, in.pixels};
    return requantize ? requant(mvau_out, layer, wanted) : mvau_out;
}

// `<layer>.requant`: the MVAU's accumulator (PE lanes) into the layer's wanted output format.
Stream Builder::requant(const Stream& acc, const std::string& layer, const fx::Format& wanted) {
    kernels::RequantConfig c;
    c.channels = acc.channels;
    c.simd = acc.lanes;
    c.input = acc.format;
    c.output = wanted;
    const std::string name = layer + ".requant";
    c.validate(name);
    const int id = add_stage(node(name, layer, c, 1, 1, acc.pixels, acc.pixels));
    consume(acc, id, 0);
    return Stream{id, 0, acc.lanes, wanted, acc.channels, acc.pixels};
}

Stream Builder::relu(const Stream& s, const std::string& layer, const std::string& name) {
    const LayerFolding& f = h_.has_layer(layer) || h_.has_layer("default") ? h_.folding(layer) : LayerFolding{};
    const int lanes = f.relu_simd > 0 ? f.relu_simd : s.lanes;
    if (f.relu_simd > 0) check_lanes(layer, "relu_simd", f.relu_simd, s.channels, "");
    kernels::ReluConfig c;
    c.channels = s.channels;
    c.simd = lanes;
    c.input = s.format;
    c.output = s.format;  // ReLU keeps the format: max(x, 0) needs no conversion
    c.validate(name);
    const Stream in = to_lanes(s, lanes, name);
    const int id = add_stage(node(name, layer, c, 1, 1, in.pixels, in.pixels));
    consume(in, id, 0);
    return Stream{id, 0, lanes, c.output, s.channels, s.pixels};
}

// A residual block: net1 (conv-BN-ReLU), net2 (conv-BN), [+ bypass], ReLU.
Stream Builder::block(const Stream& in, const ModelStageSpec& st, BlockPlace place, int b, int width) {
    const std::string prefix = block_name(st, place, b);
    const std::string net1 = block_layer(st, place, b, 1), net2 = block_layer(st, place, b, 2);
    const int mid = (int)std::lround(width * m_.res_expansion);
    Stream x = in, bypass;
    if (skip_) std::tie(x, bypass) = split(in, prefix + ".split");
    Stream y = relu(mvau(x, net1, mid, kernels::MvauVariant::Conv, h_.activation), net1, net1 + ".relu");
    y = mvau(y, net2, width, kernels::MvauVariant::Conv, h_.activation);
    if (skip_) {
        kernels::AddConfig a;
        a.channels = width;
        a.simd = y.lanes;
        a.input_a = y.format;
        a.input_b = bypass.format;
        a.output = y.format;
        a.validate(prefix + ".add");
        bypass = to_lanes(bypass, y.lanes, prefix + ".add");
        const int id = add_stage(node(prefix + ".add", prefix, a, 2, 1, y.pixels, y.pixels));
        consume(y, id, 0);
        consume(bypass, id, 1);
        y = Stream{id, 0, a.simd, a.output, width, y.pixels};
    }
    return relu(y, net2, prefix + ".relu");
}

std::pair<Stream, Stream> Builder::grouper(const Stream& xyz, const Stream& features, const ModelStageSpec& st,
                                           int width) {
    kernels::GrouperConfig c;
    c.sampling = kernels::parse_sampling(m_.sampling);
    c.sort = kernels::parse_knn_sort(m_.knn_sort);
    c.WL = point_.width;
    c.IWL = point_.int_bits;
    c.N = (int)xyz.pixels;
    c.G = st.groups;
    c.S = st.neighbours;
    c.PEs = h_.knn_pes;
    c.D = width;
    c.lfsr = h_.lfsr;
    c.init_farthest = m_.fps_start;
    c.feature = features.format;
    c.distance = kernels::DistanceConfig::knn_default();
    c.distance.format = h_.distance;
    c.distance.INF = h_.distance_inf;
    const std::string name = st.name + ".group";
    try {
        c.validate();
    } catch (const InputError& e) {
        throw InputError("layer '" + name + "': " + e.what());
    }
    const Stream f = to_lanes(features, width, name);
    const int id = add_stage(node(name, st.name, c, 2, 2, xyz.pixels, (std::uint64_t)c.G));
    g_.stages[id].res_type = h_.knn_res_type;
    consume(xyz, id, 0);
    consume(f, id, 1);
    return {Stream{id, 0, 3, xyz.format, 3, (std::uint64_t)c.G},
            Stream{id, 1, 2 * width, f.format, 2 * width, (std::uint64_t)c.G * c.S}};
}

void Builder::check_lanes(const std::string& layer, const char* key, int lanes, int channels,
                          const char* what) const {
    if (lanes > 0 && channels > 0 && channels % lanes == 0) return;
    const std::string field = "layers." + (h_.has_layer(layer) ? layer : std::string("default")) + "." + key;
    throw InputError(h_.file + ": field '" + field + "': got '" + std::to_string(lanes) + "', expected a divisor of the " +
                     std::to_string(channels) + " " + what + (*what ? " " : "") + "channels of layer '" + layer +
                     "': " + kernels::divisors_text(channels));
}

void Builder::finish_checks() {
    if (o_.weights_file)
        for (const auto& [layer, l] : o_.weights_file->layers)
            if (!layers_seen_.count(layer))
                throw InputError(o_.weights_file->file + ": /layers/" + layer + ": no layer of that name in model '" +
                                 m_.name + "' (" + m_.file + ")");
    for (const auto& [layer, f] : h_.layers)
        if (layer != "default" && !layers_seen_.count(layer))
            throw InputError(h_.file + ": field 'layers." + layer + "': no layer of that name in model '" + m_.name +
                             "' (" + m_.file + ")" +
                             did_you_mean(layer, std::vector<std::string>(layers_seen_.begin(), layers_seen_.end()),
                                          "layers."));
    for (const auto& [key, l] : h_.latency) {
        bool found = false;
        for (const auto& s : g_.stages) found = found || s.name == key || s.kind() == key;
        if (!found)
            throw InputError(h_.file + ": field 'latency." + key + "': neither a stage of the graph nor a stage kind");
    }
    for (auto& c : g_.channels) {
        if (auto it = h_.fifo_depths.find(c.name); it != h_.fifo_depths.end()) c.depth = it->second;
        else if (h_.fifo_default_depth) c.depth = *h_.fifo_default_depth;
    }
    for (const auto& [name, d] : h_.fifo_depths)
        if (g_.channel_index(name) < 0)
            throw InputError(h_.file + ": field 'fifo.depths." + name + "': no channel of that name (see the run " +
                             "report's fifos[].name)");
    if (h_.expect_points && *h_.expect_points != m_.points)
        throw InputError(h_.file + ": field 'expect_model.points': the config was made for " +
                         std::to_string(*h_.expect_points) + " points, model " + m_.file + " has " +
                         std::to_string(m_.points));
    for (const auto& st : m_.stages)
        if (h_.expect_neighbours && *h_.expect_neighbours != st.neighbours)
            throw InputError(h_.file + ": field 'expect_model.neighbours': the config was made for k = " +
                             std::to_string(*h_.expect_neighbours) + ", model stage " + st.name + " has " +
                             std::to_string(st.neighbours));
    if (!h_.expect_groups.empty()) {
        bool same = h_.expect_groups.size() == m_.stages.size();
        for (std::size_t i = 0; same && i < m_.stages.size(); ++i) same = h_.expect_groups[i] == m_.stages[i].groups;
        if (!same)
            throw InputError(h_.file + ": field 'expect_model.groups': the model's stages sample other group counts (" +
                             m_.file + ")");
    }
}

Graph Builder::build() {
    g_.model_name = m_.name;
    g_.hw_name = h_.name;
    g_.device = h_.device;
    g_.published = h_.published;
    g_.clock_mhz = h_.clock_mhz;
    g_.points = m_.points;
    g_.classes = m_.classes;
    g_.point_format = point_;
    g_.library = h_.library;
    g_.weights_source = !o_.with_weights            ? "none (timing and resources only)"
                        : !o_.weights_source.empty() ? o_.weights_source
                        : o_.weights_file        ? (o_.weights_file->file.empty() ? o_.weights_file->source
                                                                                   : o_.weights_file->file)
                                                 : "seeded random (seed " + std::to_string(o_.seed) + ")";
    if (m_.normalization != "none")
        throw InputError(m_.file + ": field 'normalization': got '" + m_.normalization +
                         "', expected none: the hardware grouper does not normalise (spec section 7); '" +
                         m_.normalization + "' exists only in the float reference");
    if (point_.width > 32)
        throw InputError(h_.file + ": field 'formats.point': " + point_.str() + " is wider than 32 bits");
    if (h_.label_bits < 31 && (1LL << h_.label_bits) < m_.classes)
        throw InputError(h_.file + ": field 'formats.label_bits': got '" + std::to_string(h_.label_bits) +
                         "', expected enough bits for " + std::to_string(m_.classes) + " classes");

    Stream points{-1, 0, 3, point_, 3, (std::uint64_t)m_.points};
    auto [to_embed, xyz] = split(points, "points.split");
    const std::string embed = embed_layer();
    Stream feat =
        relu(mvau(to_embed, embed, m_.embedding, kernels::MvauVariant::Conv, h_.activation), embed, embed + ".relu");
    int width = m_.embedding;
    for (const auto& st : m_.stages) {
        auto [new_xyz, grouped] = grouper(xyz, feat, st, width);
        const int out = width * st.expansion;
        const std::string transfer = transfer_layer(st);
        Stream x = relu(mvau(grouped, transfer, out, kernels::MvauVariant::Conv, h_.activation), transfer,
                        transfer + ".relu");
        for (int b = 0; b < st.pre_blocks; ++b) x = block(x, st, BlockPlace::Pre, b, out);
        kernels::MaxPoolConfig p;
        p.channels = out;
        p.simd = x.lanes;
        p.window = st.neighbours;
        p.input = x.format;
        p.output = x.format;
        p.validate(st.name + ".pool");
        const int pid = add_stage(node(st.name + ".pool", st.name, p, 1, 1, x.pixels, x.pixels / p.window));
        consume(x, pid, 0);
        x = Stream{pid, 0, x.lanes, x.format, out, x.pixels / p.window};
        for (int b = 0; b < st.pos_blocks; ++b) x = block(x, st, BlockPlace::Pos, b, out);
        feat = x;
        xyz = new_xyz;  // the last stage's new_xyz stays unconnected (discarded)
        width = out;
    }
    {
        kernels::MaxPoolConfig p;
        p.channels = width;
        p.simd = feat.lanes;
        p.window = (int)feat.pixels;
        p.input = feat.format;
        p.output = feat.format;
        p.validate("global.pool");
        const int pid = add_stage(node("global.pool", "", p, 1, 1, feat.pixels, 1));
        consume(feat, pid, 0);
        feat = Stream{pid, 0, feat.lanes, feat.format, width, 1};
    }
    std::size_t fc = 1;
    for (int hsize : m_.classifier) {
        const std::string layer = fc_layer(fc++);
        feat = relu(mvau(feat, layer, hsize, kernels::MvauVariant::Fc, h_.activation), layer, layer + ".relu");
    }
    const std::string last = fc_layer(fc);
    Stream scores = mvau(feat, last, m_.classes, kernels::MvauVariant::Fc, h_.score);
    kernels::LabelSelectConfig ls;
    ls.num_classes = m_.classes;
    ls.pe = scores.lanes;
    ls.num_top = 1;
    ls.input = scores.format;
    ls.label_bits = h_.label_bits;
    ls.validate("label");
    const int lid = add_stage(node("label", "", ls, 1, 1, 1, 1));
    g_.score_channel = consume(scores, lid, 0);
    consume(Stream{lid, 0, 1, ls.output_format(), 1, 1}, -1, 0);
    finish_checks();
    return std::move(g_);
}

}  // namespace


Graph build_graph(const ModelSpec& model, const HwSpec& hw, const BuildOptions& options) {
    return Builder(model, hw, options).build();
}

}  // namespace hls4pc::graph
