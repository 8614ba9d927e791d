#include "resources/resource_estimate.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>
#include <stdexcept>

#include "graph/stage_kind.hpp"
#include "resources/resource_model_of.hpp"
#include "timing/latency_model.hpp"

namespace hls4pc::resources {

namespace {

double fraction(double used, double capacity) {
    if (capacity > 0) return used / capacity;
    return used > 0 ? std::numeric_limits<double>::infinity() : 0.0;
}

}  // namespace

ResourceEstimate estimate_resources(const graph::Graph& g, const std::vector<std::uint64_t>& fifo_depths_words,
                                    const ResourceModel& m, const Device& d) {
    if (fifo_depths_words.size() != g.channels.size())
        throw std::logic_error("estimate_resources: " + std::to_string(fifo_depths_words.size()) +
                               " FIFO depths for " + std::to_string(g.channels.size()) + " channels");
    ResourceEstimate e;
    e.model_name = m.name;
    e.model_file = m.file;
    e.device = d;
    e.safe_fraction = m.safe_fraction;
    for (const auto& s : g.stages) {
        const StageResources r = graph::stage_kind_of(s.config).resources->estimate_stage(s, m);
        e.stages.push_back(StageResourceEstimate{s.name, s.kind(), r.res, r.notes});
        e.stages_total += r.res;
    }
    for (std::size_t i = 0; i < g.channels.size(); ++i) {
        const auto& c = g.channels[i];
        const FifoEstimate f = fifo_resources(m, (std::uint64_t)c.width_bits(), fifo_depths_words[i]);
        e.fifos.push_back(FifoResourceEstimate{c.name, c.width_bits(), fifo_depths_words[i], f.implementation, f.res});
        e.fifos_total += f.res;
    }
    e.shell = shell_resources(m);
    e.total = e.stages_total + e.fifos_total + e.shell;
    const Resources capacity = d.capacity();
    for (std::size_t i = 0; i < Resources::kCount; ++i) {
        e.utilisation[i] = fraction(e.total[i], capacity[i]);
        if (e.utilisation[i] > 1.0) e.over_resources.push_back(Resources::kNames[i]);
        if (e.utilisation[i] > m.safe_fraction) e.over_safe_resources.push_back(Resources::kNames[i]);
    }
    e.over = !e.over_resources.empty();
    e.over_safe = !e.over_safe_resources.empty();
    const Resources low = m.band.low(), high = m.band.high();
    double worst_low = 0, worst_high = 0;  // the largest utilisation at each end of the band
    for (std::size_t i = 0; i < Resources::kCount; ++i) {
        e.total_low[i] = low[i] * e.total[i];
        e.total_high[i] = high[i] * e.total[i];
        e.utilisation_low[i] = fraction(e.total_low[i], capacity[i]);
        e.utilisation_high[i] = fraction(e.total_high[i], capacity[i]);
        worst_low = std::max(worst_low, e.utilisation_low[i]);
        worst_high = std::max(worst_high, e.utilisation_high[i]);
    }
    auto verdict = [&](double limit) { return worst_high <= limit ? "yes" : worst_low > limit ? "no" : "maybe"; };
    e.fits = verdict(1.0);
    e.fits_safe = verdict(m.safe_fraction);
    return e;
}

// ---- roofline --------------------------------------------------------------------------------

namespace {

struct Layer {
    std::string name;
    double macs = 0;
    MacLaneCost cost;
    std::uint64_t floor = 0;  // cycles at PE = C_out, SIMD = C_in
};

struct Grouper {
    std::string name;
    graph::StageNode node;  // a copy whose PEs we vary
    Resources pe;
    std::uint64_t floor = 0;  // cycles at X = N
    std::uint64_t cycles(int x) {
        std::get<kernels::GrouperConfig>(node.config).PEs = x;
        return timing::latency_model("grouper").schedule(node).busy_cycles();
    }
    // The fewest PEs giving at most `c` cycles (the cycles fall with X); 0 if none does.
    int pes_for(std::uint64_t c) {
        const int n = std::get<kernels::GrouperConfig>(node.config).N;
        if (floor > c) return 0;
        int lo = 1, hi = n;
        while (lo < hi) {
            const int mid = lo + (hi - lo) / 2;
            if (cycles(mid) <= c) hi = mid;
            else lo = mid + 1;
        }
        return lo;
    }
};

struct Need {
    bool feasible = false;
    double lut = 0, dsp = 0, lanes = 0;
    std::vector<std::pair<std::string, int>> pes;
};

class RooflineSearch {
public:
    RooflineSearch(const graph::Graph& g, const Device& d, const ResourceModel& m) {
        lut_budget_ = std::max(0.0, d.lut - m.shell.lut);
        dsp_budget_ = std::max(0.0, d.dsp - m.shell.dsp);
        for (const auto& s : g.stages) {
            if (s.kind() == "mvau") {
                const auto& c = std::get<kernels::MvauConfig>(s.config);
                Layer l{s.name, s.macs_per_frame, mvau_lane_cost(c, m), 0};
                graph::StageNode full = s;
                auto& fc = std::get<kernels::MvauConfig>(full.config);
                fc.pe = fc.out_channels;
                fc.simd = fc.in_channels;
                full.latency.schedule = graph::ScheduleSource::Ideal;  // a roofline of the ideal schedule
                l.floor = timing::latency_model("mvau").schedule(full).busy_cycles();
                total_macs_ += l.macs;
                layers_.push_back(l);
            } else if (s.kind() == "grouper") {
                graph::StageNode ideal = s;
                ideal.latency.schedule = graph::ScheduleSource::Ideal;
                Grouper gr{s.name, ideal, grouper_pe_cost(std::get<kernels::GrouperConfig>(s.config), m, s.res_type), 0};
                gr.floor = gr.cycles(std::get<kernels::GrouperConfig>(s.config).N);
                groupers_.push_back(std::move(gr));
            }
        }
        // DSP lanes go first to the layers where a DSP saves the most LUTs.
        std::sort(layers_.begin(), layers_.end(), [](const Layer& a, const Layer& b) {
            return saving(a) > saving(b);
        });
        source_floor_ = timing::source_schedule(g).busy_cycles();
    }

    static double saving(const Layer& l) {
        return l.cost.dsp_lane_dsps > 0 ? (l.cost.lut_lane_luts - l.cost.dsp_lane_luts) / l.cost.dsp_lane_dsps : 0;
    }

    // What `c` cycles a frame needs; `mac` / `knn` choose the parts counted, `floors` the
    // unfolded minimum of each stage.
    Need need(std::uint64_t c, bool mac, bool knn, bool floors) {
        Need n;
        if (floors && source_floor_ > c && mac && knn) return n;
        if (knn)
            for (auto& gr : groupers_) {
                const int x = gr.pes_for(c);
                if (x == 0) return n;
                n.lut += x * gr.pe.lut;
                n.dsp += x * gr.pe.dsp;
                n.pes.emplace_back(gr.name, x);
            }
        if (mac) {
            double dsp_left = dsp_budget_ - n.dsp;
            for (const auto& l : layers_) {
                if (floors && l.floor > c) return n;
                const double lanes = l.macs / (double)c;
                double on_dsp = 0;
                if (saving(l) > 0 && dsp_left > 0) on_dsp = std::min(lanes, dsp_left / l.cost.dsp_lane_dsps);
                dsp_left -= on_dsp * l.cost.dsp_lane_dsps;
                n.dsp += on_dsp * l.cost.dsp_lane_dsps;
                n.lut += on_dsp * l.cost.dsp_lane_luts + (lanes - on_dsp) * l.cost.lut_lane_luts;
                n.lanes += lanes;
            }
        }
        n.feasible = n.lut <= lut_budget_ * (1 + 1e-12) && n.dsp <= dsp_budget_ * (1 + 1e-12);
        return n;
    }

    // The fewest cycles a frame with need(...) feasible; 0 if none up to 2^62.
    std::uint64_t min_cycles(bool mac, bool knn, bool floors) {
        std::uint64_t lo = 1;
        if (floors) lo = std::max<std::uint64_t>(lo, floor_cycles(mac, knn));
        if (need(lo, mac, knn, floors).feasible) return lo;
        std::uint64_t hi = lo;
        do {
            if (hi > (std::uint64_t(1) << 61)) return 0;
            hi *= 2;
        } while (!need(hi, mac, knn, floors).feasible);
        while (hi - lo > 1) {  // lo infeasible, hi feasible
            const std::uint64_t mid = lo + (hi - lo) / 2;
            if (need(mid, mac, knn, floors).feasible) hi = mid;
            else lo = mid;
        }
        return hi;
    }

    std::uint64_t floor_cycles(bool mac, bool knn, std::string* stage = nullptr) const {
        std::uint64_t f = 0;
        auto take = [&](std::uint64_t v, const std::string& name) {
            if (v > f) {
                f = v;
                if (stage) *stage = name;
            }
        };
        if (mac && knn) take(source_floor_, "source");
        if (mac)
            for (const auto& l : layers_) take(l.floor, l.name);
        if (knn)
            for (const auto& gr : groupers_) take(gr.floor, gr.name);
        return f;
    }

    double lut_budget_ = 0, dsp_budget_ = 0, total_macs_ = 0;
    std::uint64_t source_floor_ = 0;
    std::vector<Layer> layers_;
    std::vector<Grouper> groupers_;
};

std::string fmt(double v, int decimals = 0) {
    char buf[64];
    std::snprintf(buf, sizeof buf, "%.*f", decimals, v);
    return buf;
}

}  // namespace

Roofline roofline(const graph::Graph& g, const Device& d, const ResourceModel& m, double clock_mhz) {
    RooflineSearch s(g, d, m);
    Roofline r;
    r.clock_mhz = clock_mhz;
    const double hz = clock_mhz * 1e6;
    auto sps = [&](std::uint64_t c) { return c ? hz / (double)c : 0.0; };

    const std::uint64_t c_mac = s.layers_.empty() ? 0 : s.min_cycles(true, false, false);
    const std::uint64_t c_knn = s.groupers_.empty() ? 0 : s.min_cycles(false, true, true);
    std::string unfold_stage;
    const std::uint64_t c_unfold = s.floor_cycles(true, true, &unfold_stage);
    const std::uint64_t c = s.min_cycles(true, true, true);
    r.mac_bound_sps = sps(c_mac);
    r.mac_lanes_max = c_mac ? s.total_macs_ / (double)c_mac : 0;
    r.knn_bound_sps = s.groupers_.empty() ? std::numeric_limits<double>::infinity() : sps(c_knn);
    r.unfold_bound_sps = sps(c_unfold);
    r.unfold_stage = unfold_stage;
    r.cycles_per_frame = c;
    r.samples_per_second = sps(c);
    if (c == 0) {
        r.binding = "none";
        r.detail = "nothing fits: the shell and one distance PE a grouper exceed the device";
        return r;
    }
    const Need n = s.need(c, true, true, true);
    r.mac_lanes = n.lanes;
    r.knn_pes = n.pes;
    if (c == c_unfold) {
        r.binding = "unfold";
        r.detail = unfold_stage + " at full parallelism takes " + std::to_string(c_unfold) + " cycles a frame";
    } else {
        // What one cycle less would exceed (c - 1 >= every stage's unfolded cycles here).
        const Need tighter = s.need(c - 1, true, true, true);
        const bool lut_over = tighter.lut > s.lut_budget_ * (1 + 1e-12);
        const bool dsp_over = tighter.dsp > s.dsp_budget_ * (1 + 1e-12);
        r.binding_resource = lut_over && dsp_over ? "lut+dsp" : dsp_over ? "dsp" : "lut";
        r.binding = c_mac >= c_knn ? "mac" : "knn";
        const double worst_alone = (double)std::max(c_mac, c_knn);
        r.shared = !s.groupers_.empty() && !s.layers_.empty() && (double)c > 1.01 * worst_alone;
        std::string pes;
        for (const auto& [name, x] : n.pes) pes += (pes.empty() ? "" : ", ") + name + " X=" + std::to_string(x);
        r.detail = fmt(n.lanes) + " MAC lanes" + (pes.empty() ? "" : " and distance PEs " + pes) + " fill the " +
                   r.binding_resource + " budget (" + d.name + " less the shell) at " + std::to_string(c) +
                   " cycles a frame";
        if (r.binding_resource == "lut" && s.dsp_budget_ > 0 && n.dsp >= 0.995 * s.dsp_budget_)
            r.detail += ", every DSP used";
        if (r.shared)
            r.detail += "; MAC lanes and distance PEs compete for it (alone: " + fmt(r.mac_bound_sps, 1) +
                        " and " + fmt(r.knn_bound_sps, 1) + " samples/s)";
    }
    return r;
}

double roofline_samples_per_second(const graph::Graph& g, const Device& d, const ResourceModel& m, double clock_mhz) {
    return roofline(g, d, m, clock_mhz).samples_per_second;
}

}  // namespace hls4pc::resources
