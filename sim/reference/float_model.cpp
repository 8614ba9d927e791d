#include "reference/float_model.hpp"

#include <Eigen/Core>

#include <algorithm>
#include <cmath>
#include <limits>
#include <set>

#include "kernels/urs.hpp"
#include "util/error.hpp"

namespace hls4pc::reference {

namespace {

using Mat = Eigen::Matrix<float, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor>;
using RowVec = Eigen::Matrix<float, 1, Eigen::Dynamic>;
using MapMat = Eigen::Map<Mat>;
using CMapMat = Eigen::Map<const Mat>;
using Buffer = std::vector<float>;

// A rows x cols view of `b`, grown when needed (never shrunk: the buffers are reused).
MapMat view(Buffer& b, Eigen::Index rows, Eigen::Index cols) {
    const std::size_t need = (std::size_t)rows * (std::size_t)cols;
    if (b.size() < need) b.resize(need);
    return MapMat(b.data(), rows, cols);
}

// The activations of one frame (pixel-major, channel-minor).
struct Workspace {
    Buffer xyz, feat, grouped, act, hidden, spare, pooled;
};

struct Dense {
    std::string name;
    int out = 0, in = 0;
    Mat w;       // out x in
    RowVec b;    // out
};

struct Block {
    int net1 = -1, net2 = -1;  // indices into Impl::dense
};

struct StagePlan {
    graph::ModelStageSpec spec;
    int in_points = 0;  // N of this stage (the previous stage's G, or model.points)
    int D = 0;          // input feature width
    int W = 0;          // stage width
    int transfer = -1;
    std::vector<Block> pre, pos;
    std::vector<float> alpha, beta;  // 'anchor' only: D values each
};

std::string shape(int out, int in) { return "[" + std::to_string(out) + ", " + std::to_string(in) + "]"; }

bool all_finite(const std::vector<float>& v) {
    for (float x : v)
        if (!std::isfinite(x)) return false;
    return true;
}

}  // namespace

struct FloatModel::Impl {
    graph::ModelSpec model;
    FloatOptions options;
    bool anchor = false;
    std::vector<Dense> dense;
    int embed = -1;
    std::vector<StagePlan> stages;
    std::vector<int> fc;

    int add_layer(const io::WeightsFile& w, const std::string& name, int out, int in) {
        const std::string where = "weights" + (w.file.empty() ? std::string() : " file " + w.file) + ": layer '" +
                                  name + "'";
        auto it = w.layers.find(name);
        if (it == w.layers.end())
            throw InputError(where + ": absent, the model '" + model.name + "' needs it with shape " +
                             shape(out, in));
        const io::LayerWeights& l = it->second;
        if (l.weight_float.empty())
            throw InputError(where + ": has no float weights (weight_float), which the float reference needs");
        if (l.out_channels != out || l.in_channels != in)
            throw InputError(where + ": shape " + shape(l.out_channels, l.in_channels) + " does not fit the model '" +
                             model.name + "', expected " + shape(out, in));
        if (l.weight_float.size() != (std::size_t)out * (std::size_t)in)
            throw InputError(where + ": weight_float has " + std::to_string(l.weight_float.size()) +
                             " values, expected " + shape(out, in) + " = " +
                             std::to_string((std::size_t)out * (std::size_t)in));
        if (l.bias_float.size() != (std::size_t)out)
            throw InputError(where + ": bias_float has " + std::to_string(l.bias_float.size()) +
                             " values, expected " + std::to_string(out) +
                             (l.bias_float.empty() ? " (absent)" : ""));
        if (!all_finite(l.weight_float) || !all_finite(l.bias_float))
            throw InputError(where + ": weight_float or bias_float holds a NaN or infinity");
        Dense d;
        d.name = name;
        d.out = out;
        d.in = in;
        d.w = Eigen::Map<const Mat>(l.weight_float.data(), out, in);
        d.b = Eigen::Map<const RowVec>(l.bias_float.data(), out);
        dense.push_back(std::move(d));
        return (int)dense.size() - 1;
    }

    void check_model() const {
        const std::string where = "model '" + model.name + "'" + (model.file.empty() ? "" : " (" + model.file + ")");
        if (model.points < 1) throw InputError(where + ": points " + std::to_string(model.points) + ", expected >= 1");
        if (model.embedding < 1 || model.classes < 1 || model.stages.empty())
            throw InputError(where + ": needs an embedding width, classes and at least one stage");
        if (model.sampling != "urs" && model.sampling != "fps")
            throw InputError(where + ": sampling '" + model.sampling + "', expected urs or fps");
        if (model.knn_sort != "selection" && model.knn_sort != "insertion")
            throw InputError(where + ": knn_sort '" + model.knn_sort + "', expected selection or insertion");
        if (model.normalization != "none" && model.normalization != "anchor")
            throw InputError(where + ": normalization '" + model.normalization + "', expected none or anchor");
        int n = model.points;
        for (const auto& st : model.stages) {
            if (st.groups < 1 || st.groups > n || st.neighbours < 1 || st.neighbours > n)
                throw InputError(where + ": stage " + st.name + ": groups " + std::to_string(st.groups) +
                                 " and neighbours " + std::to_string(st.neighbours) + " must be 1.." +
                                 std::to_string(n) + " (its input points)");
            if (st.expansion < 1 || st.pre_blocks < 0 || st.pos_blocks < 0)
                throw InputError(where + ": stage " + st.name + ": bad expansion or block count");
            if (model.sampling == "fps" && (model.fps_start < 0 || model.fps_start >= n))
                throw InputError(where + ": fps_start " + std::to_string(model.fps_start) + " is not a point of stage " +
                                 st.name + " (0.." + std::to_string(n - 1) + ")");
            if (model.sampling == "urs" && n > 65536)
                throw InputError(where + ": stage " + st.name + ": URS indices are 16 bits, " + std::to_string(n) +
                                 " points do not fit");
            n = st.groups;
        }
        for (int h : model.classifier)
            if (h < 1) throw InputError(where + ": classifier width " + std::to_string(h) + ", expected >= 1");
    }

    void build(const io::WeightsFile& w) {
        check_model();
        options.lfsr.validate();
        anchor = model.normalization == "anchor";
        embed = add_layer(w, graph::embed_layer(), model.embedding, 3);
        int width = model.embedding;
        int n = model.points;
        for (const auto& st : model.stages) {
            StagePlan p;
            p.spec = st;
            p.in_points = n;
            p.D = width;
            p.W = width * st.expansion;
            const int mid = (int)std::lround(p.W * model.res_expansion);
            if (mid < 1)
                throw InputError("model '" + model.name + "': stage " + st.name + ": res_expansion " +
                                 std::to_string(model.res_expansion) + " gives no channels");
            p.transfer = add_layer(w, graph::transfer_layer(st), p.W, 2 * p.D);
            auto add_block = [&](graph::BlockPlace place, int b) {
                Block bl;
                bl.net1 = add_layer(w, graph::block_layer(st, place, b, 1), mid, p.W);
                bl.net2 = add_layer(w, graph::block_layer(st, place, b, 2), p.W, mid);
                return bl;
            };
            for (int b = 0; b < st.pre_blocks; ++b) p.pre.push_back(add_block(graph::BlockPlace::Pre, b));
            for (int b = 0; b < st.pos_blocks; ++b) p.pos.push_back(add_block(graph::BlockPlace::Pos, b));
            if (anchor) {
                const std::string where = "weights" + (w.file.empty() ? std::string() : " file " + w.file) +
                                          ": geo of stage '" + st.name + "'";
                auto it = w.geo.find(st.name);
                if (it == w.geo.end())
                    throw InputError(where + ": absent, 'anchor' normalisation needs alpha and beta of " +
                                     std::to_string(p.D) + " values");
                if (it->second.alpha.size() != (std::size_t)p.D || it->second.beta.size() != (std::size_t)p.D)
                    throw InputError(where + ": alpha has " + std::to_string(it->second.alpha.size()) +
                                     " and beta " + std::to_string(it->second.beta.size()) + " values, expected " +
                                     std::to_string(p.D) + " (the stage's input channels)");
                if (!all_finite(it->second.alpha) || !all_finite(it->second.beta))
                    throw InputError(where + ": alpha or beta holds a NaN or infinity");
                p.alpha = it->second.alpha;
                p.beta = it->second.beta;
            }
            if (model.sampling == "urs") {
                kernels::UrsConfig u;
                u.MAX_N = n;
                u.MAX_NPOINT = st.groups;
                u.INDEX_WIDTH = 16;
                u.lfsr = options.lfsr;
                u.steps = kernels::UrsSteps::AllButLast;
                try {
                    u.validate();
                } catch (const InputError& e) {
                    throw InputError("stage " + st.name + ": URS: " + e.what());
                }
            }
            stages.push_back(std::move(p));
            width = stages.back().W;
            n = st.groups;
        }
        int in = width;
        for (std::size_t i = 0; i <= model.classifier.size(); ++i) {
            const int out = i < model.classifier.size() ? model.classifier[i] : model.classes;
            fc.push_back(add_layer(w, graph::fc_layer(i + 1), out, in));
            in = out;
        }
        // A layer of the file the model does not have: the file was made for another model.
        std::set<std::string> known;
        for (const auto& d : dense) known.insert(d.name);
        for (const auto& [name, l] : w.layers)
            if (!known.count(name))
                throw InputError("weights" + (w.file.empty() ? std::string() : " file " + w.file) + ": layer '" +
                                 name + "' is not a layer of model '" + model.name + "'");
    }

    // ---- sampling and kNN in float ---------------------------------------------------------

    std::vector<std::int64_t> sample(const StagePlan& p, const CMapMat& xyz) const {
        const int n = p.in_points, g = p.spec.groups;
        if (model.sampling == "urs") {
            kernels::UrsConfig u;
            u.MAX_N = n;
            u.MAX_NPOINT = g;
            u.INDEX_WIDTH = 16;
            u.lfsr = options.lfsr;
            u.steps = kernels::UrsSteps::AllButLast;
            kernels::Lfsr lfsr(u.lfsr);
            lfsr.reset();
            return kernels::urs_sample(u, lfsr);
        }
        // FPS (spec 6) on float distances.
        std::vector<double> dist((std::size_t)n, std::numeric_limits<double>::infinity());
        std::vector<std::int64_t> out;
        out.reserve((std::size_t)g);
        int far = model.fps_start;
        for (int s = 0; s < g; ++s) {
            out.push_back(far);
            const float* c = xyz.row(far).data();
            double maxd = -1;
            int maxidx = 0;
            for (int i = 0; i < n; ++i) {
                const double d = float_d2(xyz.row(i).data(), c);
                if (d < dist[(std::size_t)i]) dist[(std::size_t)i] = d;
                if (dist[(std::size_t)i] > maxd) {
                    maxd = dist[(std::size_t)i];
                    maxidx = i;
                }
            }
            far = maxidx;
        }
        return out;
    }

    std::vector<std::int64_t> knn(const StagePlan& p, const CMapMat& xyz,
                                  const std::vector<std::int64_t>& centers) const {
        const int n = p.in_points, k_count = p.spec.neighbours;
        const double inf = std::numeric_limits<double>::infinity();
        std::vector<std::int64_t> out;
        out.reserve(centers.size() * (std::size_t)k_count);
        std::vector<double> dist((std::size_t)n);
        std::vector<std::int64_t> idx((std::size_t)n);
        const bool selection = model.knn_sort == "selection";
        for (std::int64_t center : centers) {
            const float* c = xyz.row((Eigen::Index)center).data();
            for (int i = 0; i < n; ++i) dist[(std::size_t)i] = float_d2(xyz.row(i).data(), c);
            if (selection) {
                for (int i = 0; i < n; ++i) idx[(std::size_t)i] = i;
                for (int k = 0; k < k_count; ++k) {
                    double best = inf;
                    int b = k;
                    for (int i = k; i < n; ++i)
                        if (dist[(std::size_t)i] < best) {
                            best = dist[(std::size_t)i];
                            b = i;
                        }
                    std::swap(dist[(std::size_t)k], dist[(std::size_t)b]);
                    std::swap(idx[(std::size_t)k], idx[(std::size_t)b]);
                    out.push_back(idx[(std::size_t)k]);
                }
            } else {
                std::vector<double> sd((std::size_t)k_count, inf);
                std::vector<std::int64_t> si((std::size_t)k_count, 0);
                for (int i = 0; i < n; ++i) {
                    const double d = dist[(std::size_t)i];
                    int j = 0;
                    while (j < k_count && !(d < sd[(std::size_t)j])) ++j;
                    if (j == k_count) continue;
                    for (int m = k_count - 1; m > j; --m) {
                        sd[(std::size_t)m] = sd[(std::size_t)m - 1];
                        si[(std::size_t)m] = si[(std::size_t)m - 1];
                    }
                    sd[(std::size_t)j] = d;
                    si[(std::size_t)j] = i;
                }
                out.insert(out.end(), si.begin(), si.end());
            }
        }
        return out;
    }

    // ---- layers ------------------------------------------------------------------------------

    // y = x * W^T + b (before any ReLU) into `out` (x: rows x in), recorded under the
    // layer's name when asked.
    MapMat apply(int layer, const float* x, Eigen::Index rows, Buffer& out, FloatResult* keep) const {
        const Dense& d = dense[(std::size_t)layer];
        MapMat y = view(out, rows, d.out);
        y.rowwise() = d.b;
        y.noalias() += CMapMat(x, rows, d.in) * d.w.transpose();
        if (keep) keep->layers[d.name] = std::vector<float>(y.data(), y.data() + y.size());
        return y;
    }

    static void relu(MapMat m) { m = m.cwiseMax(0.0f); }

    // A residual block on the rows x width activations in `x` (replaced by the block's output).
    void block(const Block& b, Buffer& x, Eigen::Index rows, Workspace& ws, FloatResult* keep) const {
        const int width = dense[(std::size_t)b.net2].out;
        relu(apply(b.net1, x.data(), rows, ws.hidden, keep));
        MapMat y = apply(b.net2, ws.hidden.data(), rows, ws.spare, keep);
        if (model.skip_connections) y += CMapMat(x.data(), rows, width);
        relu(y);
        std::swap(x, ws.spare);
    }

    void check_given(const std::vector<Grouping>& given) const {
        if (given.size() != stages.size())
            throw InputError("float reference: " + std::to_string(given.size()) + " given groupings, the model has " +
                             std::to_string(stages.size()) + " stages");
        for (std::size_t s = 0; s < stages.size(); ++s) {
            const StagePlan& p = stages[s];
            const Grouping& g = given[s];
            const std::string where = "float reference: given grouping of stage " + p.spec.name;
            if (g.sampled.size() != (std::size_t)p.spec.groups ||
                g.neighbours.size() != (std::size_t)p.spec.groups * (std::size_t)p.spec.neighbours)
                throw InputError(where + ": " + std::to_string(g.sampled.size()) + " centers and " +
                                 std::to_string(g.neighbours.size()) + " neighbours, expected " +
                                 std::to_string(p.spec.groups) + " and " +
                                 std::to_string(p.spec.groups * p.spec.neighbours));
            for (const auto* v : {&g.sampled, &g.neighbours})
                for (std::int64_t i : *v)
                    if (i < 0 || i >= p.in_points)
                        throw InputError(where + ": index " + std::to_string(i) + " is not one of its " +
                                         std::to_string(p.in_points) + " input points");
        }
    }

    FloatResult run(const std::vector<float>& points, const std::vector<Grouping>* given, bool keep_layers) const {
        if (points.size() != (std::size_t)model.points * 3)
            throw InputError("float reference: " + std::to_string(points.size()) + " coordinates, expected " +
                             std::to_string(model.points) + " points x 3");
        if (!all_finite(points)) throw InputError("float reference: a point coordinate is NaN or infinite");
        if (given) check_given(*given);

        // Buffers reused from call to call on this thread: no page faults after the first frame.
        static thread_local Workspace ws;
        FloatResult r;
        FloatResult* keep = keep_layers ? &r : nullptr;
        view(ws.xyz, model.points, 3) = CMapMat(points.data(), model.points, 3);
        relu(apply(embed, ws.xyz.data(), model.points, ws.feat, keep));

        for (std::size_t s = 0; s < stages.size(); ++s) {
            const StagePlan& p = stages[s];
            const int G = p.spec.groups, K = p.spec.neighbours, D = p.D, n = p.in_points;
            const CMapMat xyz(ws.xyz.data(), n, 3), feat(ws.feat.data(), n, D);
            Grouping grp;
            if (given) {
                grp = (*given)[s];
            } else {
                grp.sampled = sample(p, xyz);
                grp.neighbours = knn(p, xyz, grp.sampled);
            }
            const Eigen::Index rows = (Eigen::Index)G * K;
            MapMat grouped = view(ws.grouped, rows, 2 * D);
            for (int g = 0; g < G; ++g) {
                const Eigen::Index c = (Eigen::Index)grp.sampled[(std::size_t)g];
                for (int k = 0; k < K; ++k) {
                    const Eigen::Index row = (Eigen::Index)g * K + k;
                    const Eigen::Index nb = (Eigen::Index)grp.neighbours[(std::size_t)row];
                    if (anchor) grouped.row(row).head(D) = feat.row(nb) - feat.row(c);
                    else grouped.row(row).head(D) = feat.row(nb);
                    grouped.row(row).tail(D) = feat.row(c);
                }
            }
            if (anchor) {
                // PointMLP's 'anchor' LocalGrouper (use_xyz false): the centered neighbour
                // features divided by their unbiased standard deviation over the whole
                // grouped tensor of the cloud (G*K*D values) plus 1e-5, then alpha * x + beta
                // per channel (D values).
                const auto x = grouped.leftCols(D);
                const double count = (double)rows * D;
                const double mean = x.cast<double>().sum() / count;
                const double ss = (x.cast<double>().array() - mean).square().sum();
                const double sd = count > 1 ? std::sqrt(ss / (count - 1)) : 0.0;
                const float denom = (float)(sd + 1e-5);
                const Eigen::Map<const RowVec> alpha(p.alpha.data(), D), beta(p.beta.data(), D);
                for (Eigen::Index row = 0; row < rows; ++row)
                    grouped.row(row).head(D) = (grouped.row(row).head(D) / denom).cwiseProduct(alpha) + beta;
            }
            relu(apply(p.transfer, ws.grouped.data(), rows, ws.act, keep));
            for (const Block& b : p.pre) block(b, ws.act, rows, ws, keep);
            const CMapMat y(ws.act.data(), rows, p.W);
            MapMat pooled = view(ws.pooled, G, p.W);
            for (int g = 0; g < G; ++g) pooled.row(g) = y.middleRows((Eigen::Index)g * K, K).colwise().maxCoeff();
            for (const Block& b : p.pos) block(b, ws.pooled, G, ws, keep);
            MapMat next_xyz = view(ws.spare, G, 3);
            for (int g = 0; g < G; ++g) next_xyz.row(g) = xyz.row((Eigen::Index)grp.sampled[(std::size_t)g]);
            std::swap(ws.xyz, ws.spare);
            std::swap(ws.feat, ws.pooled);
            r.grouping.push_back(std::move(grp));
        }

        const StagePlan& last = stages.back();
        RowVec v = CMapMat(ws.feat.data(), last.spec.groups, last.W).colwise().maxCoeff();
        for (std::size_t i = 0; i < fc.size(); ++i) {
            const Dense& d = dense[(std::size_t)fc[i]];
            RowVec y = d.b;
            y.noalias() += v * d.w.transpose();
            if (keep) keep->layers[d.name] = std::vector<float>(y.data(), y.data() + y.size());
            if (i + 1 < fc.size()) y = y.cwiseMax(0.0f);
            v = std::move(y);
        }
        r.logits.assign(v.data(), v.data() + v.size());
        r.predicted = 0;
        for (std::size_t c = 1; c < r.logits.size(); ++c)
            if (r.logits[c] > r.logits[(std::size_t)r.predicted]) r.predicted = (int)c;
        return r;
    }
};

FloatModel::FloatModel(const graph::ModelSpec& model, const io::WeightsFile& weights, const FloatOptions& options)
    : impl_(std::make_unique<Impl>()) {
    impl_->model = model;
    impl_->options = options;
    impl_->build(weights);
}

FloatModel::~FloatModel() = default;
FloatModel::FloatModel(FloatModel&&) noexcept = default;
FloatModel& FloatModel::operator=(FloatModel&&) noexcept = default;

FloatResult FloatModel::run(const std::vector<float>& points, const std::vector<Grouping>* given,
                            bool keep_layers) const {
    return impl_->run(points, given, keep_layers);
}

const graph::ModelSpec& FloatModel::model() const { return impl_->model; }

}  // namespace hls4pc::reference
