#include "kernels/knn.hpp"

#include <algorithm>
#include <limits>
#include <memory>

#include "util/error.hpp"

namespace hls4pc::kernels {

std::string_view to_string(KnnSort s) { return s == KnnSort::Selection ? "selection" : "insertion"; }

KnnSort parse_knn_sort(std::string_view t) {
    if (t == "selection" || t == "selection_sort" || t == "selection-sort") return KnnSort::Selection;
    if (t == "insertion" || t == "insertion_sort" || t == "insertion-sort") return KnnSort::Insertion;
    throw InputError("kNN sort '" + std::string(t) + "' is unknown, expected selection or insertion");
}

void KnnConfig::validate() const {
    if (N < 1 || N > 65536) throw InputError("N " + std::to_string(N) + " is out of range, expected 1..65536");
    if (K < 1 || K > N)
        throw InputError("K " + std::to_string(K) + " is out of range, expected 1..N (" + std::to_string(N) + ")");
    if (PEs < 1) throw InputError("PEs " + std::to_string(PEs) + " must be a positive integer");
    distance.validate("knn distance");
    if (distance.centroid_in_point_format)
        throw InputError("knn distance: centroid_in_point_format is an fps-only setting");
}

OverflowCounts KnnCounters::overflows() const {
    OverflowCounts out;
    distance.append_to(out, "");
    out.push_back({"float_swap", float_swap});
    return out;
}
OverflowCounts KnnCounters::hazards() const { return {{"inf_hazard", inf_hazard}}; }

struct KnnEngine::Impl {
    virtual ~Impl() = default;
    virtual bool fast() const = 0;
    virtual void neighbours(int center, std::vector<std::int64_t>& out, KnnCounters& c) = 0;
};

namespace {

template <class D>
struct EngineT final : KnnEngine::Impl {
    EngineT(const KnnConfig& cfg, const fx::Format& pt, const Frame& points)
        : cfg_(cfg), unit_(cfg_.distance, pt, points, cfg.N), inf_(unit_.inf()) {
        dist_.resize((std::size_t)cfg.N);
        idx_.resize((std::size_t)cfg.N);
        kd_.resize((std::size_t)cfg.K);
        ki_.resize((std::size_t)cfg.K);
        kf_.resize((std::size_t)cfg.K);
        if (unit_.plan_fast()) {
            dist32_.resize((std::size_t)cfg.N);
            idx32_.resize((std::size_t)cfg.N);
        }
    }

    bool fast() const override { return unit_.fast(); }

    D through_float(D v, std::uint64_t* ovf) const {
        if constexpr (std::is_same_v<D, double>) {
            return v;  // double mode models no float temporaries
        } else {
            const fx::Format& acc = unit_.acc();
            const float f = (float)acc.to_double(v);
            return fx::from_double((double)f, acc, ovf);
        }
    }

    void neighbours(int center, std::vector<std::int64_t>& out, KnnCounters& c) override {
        unit_.set_center(center, c.distance);
        const int n = cfg_.N, k_max = cfg_.K;
        if constexpr (!std::is_same_v<D, double>) {
            if (unit_.fast()) return neighbours_fast(out, c);
        }
        if (cfg_.sort == KnnSort::Selection) {
            for (int i = 0; i < n; ++i) {
                dist_[(std::size_t)i] = unit_.d2(i, c.distance);
                idx_[(std::size_t)i] = i;
            }
            for (int k = 0; k < k_max; ++k) {
                D best = inf_;
                int b = k;
                bool found = false;
                for (int i = k; i < n; ++i)
                    if (dist_[(std::size_t)i] < best) {
                        best = dist_[(std::size_t)i];
                        b = i;
                        found = true;
                    }
                if (!found) ++c.inf_hazard;
                const D tmp = dist_[(std::size_t)k];
                dist_[(std::size_t)k] = dist_[(std::size_t)b];
                dist_[(std::size_t)b] = cfg_.float_swap ? through_float(tmp, &c.float_swap) : tmp;
                std::swap(idx_[(std::size_t)k], idx_[(std::size_t)b]);
                out.push_back(idx_[(std::size_t)k]);
            }
        } else {
            insertion_reset();
            for (int i = 0; i < n; ++i) insertion_offer(unit_.d2(i, c.distance), i);
            insertion_emit(out, c);
        }
    }

    // The insertion-sort variant's list of K (dist, idx) pairs, shared by both paths:
    // initialised to (INF, 0); a point goes before the first entry it is strictly nearer
    // than (a point not below the last entry is inserted nowhere), shifting the rest down;
    // an entry never filled is an INF hazard.
    void insertion_reset() {
        std::fill(kd_.begin(), kd_.end(), inf_);
        std::fill(ki_.begin(), ki_.end(), 0);
        std::fill(kf_.begin(), kf_.end(), 0);
    }
    void insertion_offer(D d, int i) {
        const int k_max = cfg_.K;
        if (!(d < kd_[(std::size_t)k_max - 1])) return;
        int k = 0;
        while (!(d < kd_[(std::size_t)k])) ++k;
        for (int m = k_max - 1; m > k; --m) {
            kd_[(std::size_t)m] = kd_[(std::size_t)m - 1];
            ki_[(std::size_t)m] = ki_[(std::size_t)m - 1];
            kf_[(std::size_t)m] = kf_[(std::size_t)m - 1];
        }
        kd_[(std::size_t)k] = d;
        ki_[(std::size_t)k] = i;
        kf_[(std::size_t)k] = 1;
    }
    void insertion_emit(std::vector<std::int64_t>& out, KnnCounters& c) const {
        for (int k = 0; k < cfg_.K; ++k) {
            if (!kf_[(std::size_t)k]) ++c.inf_hazard;
            out.push_back(ki_[(std::size_t)k]);
        }
    }

    // The fast path (DistanceUnit::plan_fast() proved the integer distances exact): the
    // same selection and insertion as above on int32 raws (acc is at most 32 bits wide, so
    // every distance, INF and the float-swapped value are int32). Selection: the strict
    // "<" scan from i = k with best = INF picks the first position holding the minimum of
    // dist[k..N-1] when that minimum is below INF, and nothing (b = k, a hazard) otherwise.
    // That minimum and its first position come from the minima of blocks of kBlock
    // positions (of the positions >= k): the first block holding the minimum, then the
    // first position in it. A step changes only positions k and b, so only their blocks'
    // minima are recomputed: O(N / kBlock + kBlock) a step, not O(N).
    static constexpr int kBlock = 16;
    static std::int32_t block_min(const std::int32_t* dist, int from, int to, std::int32_t m) {
        for (int i = from; i < to; ++i) m = dist[i] < m ? dist[i] : m;
        return m;
    }
    void neighbours_fast(std::vector<std::int64_t>& out, KnnCounters& c) {
        const int n = cfg_.N, k_max = cfg_.K;
        std::int32_t* dist = dist32_.data();
        unit_.d2_all(dist, c.distance);
        const std::int32_t inf = (std::int32_t)inf_;
        if (cfg_.sort == KnnSort::Selection) {
            std::int32_t* idx = idx32_.data();
            for (int i = 0; i < n; ++i) idx[i] = i;
            const int blocks = (n + kBlock - 1) / kBlock;
            bmin_.resize((std::size_t)blocks);
            constexpr std::int32_t kTop = std::numeric_limits<std::int32_t>::max();
            auto refresh = [&](int blk, int from) {  // block blk's minimum over positions >= from
                const int lo = std::max(blk * kBlock, from), hi = std::min(n, (blk + 1) * kBlock);
                bmin_[(std::size_t)blk] = block_min(dist, lo, hi, kTop);
            };
            for (int blk = 0; blk < blocks; ++blk) refresh(blk, 0);
            for (int k = 0; k < k_max; ++k) {
                const int kb = k / kBlock;
                std::int32_t m = kTop;
                for (int blk = kb; blk < blocks; ++blk) m = bmin_[(std::size_t)blk] < m ? bmin_[(std::size_t)blk] : m;
                int b = k;
                if (m < inf) {
                    int blk = kb;
                    while (bmin_[(std::size_t)blk] != m) ++blk;
                    b = std::max(k, blk * kBlock);
                    while (dist[b] != m) ++b;
                } else {
                    ++c.inf_hazard;
                }
                const std::int32_t tmp = dist[k];
                dist[k] = dist[b];
                dist[b] = cfg_.float_swap ? (std::int32_t)through_float(tmp, &c.float_swap) : tmp;
                std::swap(idx[k], idx[b]);
                out.push_back(idx[k]);
                refresh(kb, k + 1);  // position k leaves the scan
                if (b / kBlock != kb) refresh(b / kBlock, k + 1);
            }
        } else {
            insertion_reset();
            for (int i = 0; i < n; ++i) insertion_offer(dist[i], i);
            insertion_emit(out, c);
        }
    }

    KnnConfig cfg_;
    detail::DistanceUnit<D> unit_;
    D inf_;
    std::vector<D> dist_, kd_;
    std::vector<std::int64_t> idx_, ki_;
    std::vector<std::uint8_t> kf_;
    std::vector<std::int32_t> dist32_, idx32_, bmin_;
};

}  // namespace

KnnEngine::KnnEngine(const KnnConfig& config, const fx::Format& point, const Frame& points) : impl_(nullptr) {
    config.validate();
    detail::check_points(points, config.N, point, "knn input");
    if (config.distance.use_double)
        impl_ = new EngineT<double>(config, point, points);
    else
        impl_ = new EngineT<std::int64_t>(config, point, points);
}

KnnEngine::~KnnEngine() { delete impl_; }

bool KnnEngine::fast_path() const { return impl_->fast(); }

void KnnEngine::neighbours(int center_index, std::vector<std::int64_t>& out, KnnCounters& counters) {
    impl_->neighbours(center_index, out, counters);
}

std::vector<std::int64_t> knn_neighbours(const KnnConfig& config, const fx::Format& point, const Frame& points,
                                         const std::vector<std::int64_t>& centers, KnnCounters* counters) {
    KnnEngine engine(config, point, points);
    for (std::size_t g = 0; g < centers.size(); ++g)
        if (centers[g] < 0 || centers[g] >= config.N)
            throw InputError("knn: center " + std::to_string(g) + " index " + std::to_string(centers[g]) +
                             " is out of range, expected 0..N-1 (" + std::to_string(config.N - 1) + ")");
    KnnCounters local;
    std::vector<std::int64_t> out;
    out.reserve(centers.size() * (std::size_t)config.K);
    for (std::int64_t c : centers) engine.neighbours((int)c, out, local);
    if (counters) {
        counters->distance.coordinate += local.distance.coordinate;
        counters->distance.center += local.distance.center;
        counters->distance.difference += local.distance.difference;
        counters->distance.d2 += local.distance.d2;
        counters->float_swap += local.float_swap;
        counters->inf_hazard += local.inf_hazard;
    }
    return out;
}

Frame gather_points(const Frame& points, const std::vector<std::int64_t>& indices) {
    Frame out;
    out.reserve(indices.size() * 3);
    for (std::int64_t i : indices)
        for (int c = 0; c < 3; ++c) out.push_back(points[(std::size_t)i * 3 + (std::size_t)c]);
    return out;
}

}  // namespace hls4pc::kernels
