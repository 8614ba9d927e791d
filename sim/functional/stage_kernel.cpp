#include "functional/stage_kernel.hpp"

#include "kernels/add.hpp"
#include "kernels/dwc.hpp"
#include "kernels/grouper.hpp"
#include "kernels/label_select.hpp"
#include "kernels/maxpool.hpp"
#include "kernels/mvau_engine.hpp"
#include "kernels/relu.hpp"

namespace hls4pc::functional {

void StageCounters::add(const kernels::OverflowCounts& counts) {
    for (const auto& c : counts) overflows[c.conversion] += c.count;
}
void StageCounters::add_hazards(const kernels::OverflowCounts& counts) {
    for (const auto& c : counts) hazards[c.conversion] += c.count;
}
void StageCounters::add(const StageCounters& other) {
    for (const auto& [k, v] : other.overflows) overflows[k] += v;
    for (const auto& [k, v] : other.hazards) hazards[k] += v;
}
std::uint64_t StageCounters::total_overflows() const {
    std::uint64_t t = 0;
    for (const auto& [k, v] : overflows) t += v;
    return t;
}

namespace {

class SplitKernel final : public StageKernel {
public:
    void run(const std::array<const Frame*, 2>& in, std::array<Frame, 2>& out, StageCounters&) override {
        out[0].assign(in[0]->begin(), in[0]->end());
        out[1].assign(in[0]->begin(), in[0]->end());
    }
    void run_owned(std::array<Frame, 2>& in, std::array<Frame, 2>& out, StageCounters&) override {
        out[0].assign(in[0].begin(), in[0].end());
        out[1].swap(in[0]);
    }
};

class MvauKernel final : public StageKernel {
public:
    explicit MvauKernel(const graph::StageNode& n) : engine_(std::get<kernels::MvauConfig>(n.config), *n.weights) {}
    void run(const std::array<const Frame*, 2>& in, std::array<Frame, 2>& out, StageCounters& c) override {
        kernels::MvauCounters m;
        engine_.run(*in[0], out[0], &m);
        c.add(m.overflows());
    }

private:
    kernels::MvauEngine engine_;
};

class ReluKernel final : public StageKernel {
public:
    explicit ReluKernel(const graph::StageNode& n) : cfg_(std::get<kernels::ReluConfig>(n.config)) {}
    void run(const std::array<const Frame*, 2>& in, std::array<Frame, 2>& out, StageCounters& c) override {
        kernels::ReluCounters r;
        kernels::relu(cfg_, *in[0], out[0], &r);
        c.add(r.overflows());
    }

private:
    kernels::ReluConfig cfg_;
};

class MaxPoolKernel final : public StageKernel {
public:
    explicit MaxPoolKernel(const graph::StageNode& n) : cfg_(std::get<kernels::MaxPoolConfig>(n.config)) {}
    void run(const std::array<const Frame*, 2>& in, std::array<Frame, 2>& out, StageCounters& c) override {
        kernels::MaxPoolCounters m;
        kernels::maxpool_windowed(cfg_, *in[0], out[0], &m);
        c.add(m.overflows());
    }

private:
    kernels::MaxPoolConfig cfg_;
};

class AddKernel final : public StageKernel {
public:
    explicit AddKernel(const graph::StageNode& n) : cfg_(std::get<kernels::AddConfig>(n.config)) {}
    void run(const std::array<const Frame*, 2>& in, std::array<Frame, 2>& out, StageCounters& c) override {
        kernels::AddCounters a;
        out[0] = kernels::residual_add(cfg_, *in[0], *in[1], &a);
        c.add(a.overflows());
    }

private:
    kernels::AddConfig cfg_;
};

class DwcKernel final : public StageKernel {
public:
    explicit DwcKernel(const graph::StageNode& n) : cfg_(std::get<kernels::DwcConfig>(n.config)) {}
    void run(const std::array<const Frame*, 2>& in, std::array<Frame, 2>& out, StageCounters&) override {
        check(*in[0]);
        out[0].assign(in[0]->begin(), in[0]->end());
    }
    void run_owned(std::array<Frame, 2>& in, std::array<Frame, 2>& out, StageCounters&) override {
        // The pipeline's path: the shape is checked here, the raws by the consumer, which
        // reads this channel's format and checks its input raws itself (every kind but split
        // and dwc does) — one pass over the frame instead of two.
        cfg_.validate();
        kernels::items_of(in[0].size(), (std::size_t)cfg_.channels, "dwc input", "pixel");
        out[0].swap(in[0]);
    }

private:
    // kernels::dwc's checks (the values pass unchanged: a DWC only regroups lanes).
    void check(const Frame& in) const { (void)kernels::dwc_check(cfg_, in); }
    kernels::DwcConfig cfg_;
};

class GrouperStageKernel final : public StageKernel {
public:
    explicit GrouperStageKernel(const graph::StageNode& n) : kernel_(std::get<kernels::GrouperConfig>(n.config)) {}
    void run(const std::array<const Frame*, 2>& in, std::array<Frame, 2>& out, StageCounters& c) override {
        // r_ keeps the buffers between frames: swapping with out hands this frame's
        // results on and takes the (recycled) out buffers for the next frame.
        r_.new_points.swap(out[1]);
        kernel_.run_frame(*in[0], *in[1], r_);
        out[0].swap(r_.new_xyz);
        out[1].swap(r_.new_points);
        c.add(r_.counters.overflows());
        c.add_hazards(r_.counters.hazards());
    }
    bool last_grouping(std::vector<std::int64_t>& sampled, std::vector<std::int64_t>& neighbours) const override {
        sampled = r_.sampled;
        neighbours = r_.neighbours;
        return true;
    }

private:
    kernels::GrouperKernel kernel_;
    kernels::GrouperResult r_;
};

class LabelSelectKernel final : public StageKernel {
public:
    explicit LabelSelectKernel(const graph::StageNode& n) : cfg_(std::get<kernels::LabelSelectConfig>(n.config)) {}
    void run(const std::array<const Frame*, 2>& in, std::array<Frame, 2>& out, StageCounters&) override {
        out[0] = kernels::label_select(cfg_, *in[0]);
    }

private:
    kernels::LabelSelectConfig cfg_;
};

}  // namespace

std::unique_ptr<StageKernel> make_stage_kernel(const graph::StageNode& n) {
    const std::string kind = n.kind();
    if (kind == "split") return std::make_unique<SplitKernel>();
    if (kind == "mvau") return std::make_unique<MvauKernel>(n);
    if (kind == "relu") return std::make_unique<ReluKernel>(n);
    if (kind == "maxpool") return std::make_unique<MaxPoolKernel>(n);
    if (kind == "add") return std::make_unique<AddKernel>(n);
    if (kind == "dwc") return std::make_unique<DwcKernel>(n);
    if (kind == "grouper") return std::make_unique<GrouperStageKernel>(n);
    if (kind == "label_select") return std::make_unique<LabelSelectKernel>(n);
    throw std::logic_error("no kernel for stage kind '" + kind + "'");
}

}  // namespace hls4pc::functional
