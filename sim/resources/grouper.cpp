// Grouper: the library's grouper_urs (urs.hpp:289) and grouper_fps (fps.hpp:357) as written —
// their arrays with the partitioning their pragmas ask for, their unrolled distance PEs at the
// operand widths HLS narrows them to, their selection logic (docs/resources.md, "Grouper"):
//   grouper_urs  pts[N], emb_buf[N]           cyclic factor=PEs  -> X banks
//                dists[N], idxs[N]            block factor=PEs   -> X banks
//                sampled_idx[G]                                  -> one memory
//                idx_array[N]                 complete, indexed by i and i + rand_offset in
//                                             loops unrolled by X -> N registers, 3X read
//                                             muxes, 3X write sites (register_array_resources)
//                X distance PEs (the distance loop, UNROLL factor=PEs), X chained
//                compare-selects (the selection loop, UNROLL factor=PEs)
//   grouper_fps  pts[N], dist_buf[N], dists[N], idxs[N]  cyclic factor=PEs -> X banks
//                emb_buf[N] complete dim=2 (the D lanes of Embedding<D>) -> D banks of N
//                sampled[G], fps_idx[G]                           -> one memory each
//                X + 1 distance PEs (sampling UNROLL factor=PEs; the kNN distance loop is
//                pipelined, not unrolled), 2X compare-selects in sampling (min and max), 1
//                in the kNN selection
// Features are stored as the library declares them, Embedding<D> of ap_fixed<32,16>
// (grouper.embedding_bits), whatever format the stream carries: HLS keeps an array's
// declared element width.
#include <algorithm>
#include <cmath>

#include "resources/resource_model_of.hpp"

namespace hls4pc::resources {

namespace {

std::string i(double v) { return std::to_string((long long)std::llround(v)); }

// The widths of a distance PE's operators after HLS's bit-width narrowing: the difference of
// two coordinates of the point format cast to the distance format (acc_t) has the point's
// integer bits + 1 and the fraction bits both keep; the square is exact; the sum of three
// squares needs two more bits, and of those the assignment to acc_t keeps its integer bits
// (WRAP) above the squares' fraction bits. Never wider than acc_t.
struct PeWidths {
    int operand = 0, square = 0, sum = 0;
};

PeWidths pe_widths(const kernels::GrouperConfig& c) {
    if (c.distance.use_double) return {64, 64, 64};  // double arithmetic: no narrowing modelled
    const fx::Format& d = c.distance.format;
    const int fd = d.width - d.int_bits, fp = c.WL - c.IWL;
    const int f = std::min(fp, fd);
    PeWidths w;
    w.operand = std::max(1, std::min(d.width, c.IWL + f + 1));
    w.square = 2 * w.operand;
    w.sum = std::max(1, std::min(w.square + 2, d.int_bits + 2 * f));
    return w;
}

int distance_bits(const kernels::GrouperConfig& c) { return c.distance.use_double ? 64 : c.distance.format.width; }

class GrouperResources final : public ResourceModelOf {
public:
    CoefficientSection coefficients() const override {
        using C = GrouperCoeffs;
        return SectionSchema<C>("grouper")
            .number("base_lut", &C::base_lut, "control and the LFSR, LUTs", FitTarget::Lut)
            .number("base_ff", &C::base_ff, "control and the LFSR, FFs", FitTarget::Ff)
            .choice("ram_style", &C::ram_style, {"block", "distributed", "auto"}, "memory kind of its buffers")
            .number("index_bits", &C::index_bits, "bits of a point index", FitTarget::None, 1, 64)
            .number("embedding_bits", &C::embedding_bits, "bits of a stored feature (the library's Embedding)",
                    FitTarget::None, 1, 64)
            .number("sub_lut_per_bit", &C::sub_lut_per_bit, "LUTs a bit of the 3 subtractors of a PE", FitTarget::Lut)
            .number("adder_lut_per_bit", &C::adder_lut_per_bit, "LUTs a bit of the 2 adders of a PE", FitTarget::Lut)
            .number("pe_ff_per_bit", &C::pe_ff_per_bit, "FFs a bit of each PE operator's output", FitTarget::Ff)
            .number("select_lut_per_bit", &C::select_lut_per_bit, "LUTs a distance + index bit, per candidate",
                    FitTarget::Lut)
            .number("select_ff_per_bit", &C::select_ff_per_bit,
                    "FFs a distance + index bit of the running minimum and the candidates", FitTarget::Ff)
            .number("output_ff_per_bit", &C::output_ff_per_bit, "FFs a bit of the output vector and the center",
                    FitTarget::Ff);
    }
    StageResources estimate_stage(const graph::StageNode& n, const ResourceModel& m) const override {
        const auto& c = std::get<kernels::GrouperConfig>(n.config);
        const auto& k = m.stage<GrouperCoeffs>("grouper");
        const bool urs = c.sampling == kernels::Sampling::URS;
        const std::uint64_t N = (std::uint64_t)c.N, X = (std::uint64_t)c.PEs, G = (std::uint64_t)c.G,
                            D = (std::uint64_t)c.D;
        const std::uint64_t bank = (N + X - 1) / X;  // cyclic and block partitions alike
        const std::uint64_t wd = (std::uint64_t)distance_bits(c), wi = (std::uint64_t)k.index_bits,
                            we = (std::uint64_t)k.embedding_bits, wp = 3 * (std::uint64_t)c.WL;
        StageResources out;
        Resources& r = out.res;
        auto mem = [&](const std::string& what, std::uint64_t width, std::uint64_t depth, std::uint64_t banks) {
            std::string note;
            r += memory_resources(m.memory, k.ram_style, width, depth, banks, &note);
            out.notes.push_back(what + " " + note);
        };
        mem("pts (cyclic X)", wp, bank, X);
        mem("dists", wd, bank, X);
        mem("idxs", wi, bank, X);
        std::uint64_t pes = X, selects = X;
        if (urs) {
            // emb_buf[N] of Embedding<D>: the struct's data[D] field is an [N][D] array; cyclic
            // on its first dimension, each bank holds ceil(N/X) rows of D features.
            mem("emb_buf (cyclic X, D a row)", we, bank * D, X);
            mem("sampled_idx", wi, G, 1);
            std::string note;
            r += register_array_resources(m.memory, wi, N, 3 * X, 3 * X, &note);
            out.notes.push_back("idx_array " + note);
        } else {
            mem("dist_buf (cyclic X)", wd, bank, X);
            mem("emb_buf (complete dim=2: a bank a feature)", we, N, D);
            mem("sampled", wp, G, 1);
            mem("fps_idx", wi, G, 1);
            pes = X + 1;          // + the kNN distance loop's one (pipelined, not unrolled)
            selects = 2 * X + 1;  // sampling: the min update and the max search a PE; kNN: one
        }

        const Resources pe = grouper_pe_cost(c, m, n.res_type);
        r += (double)pes * pe;
        const PeWidths w = pe_widths(c);
        out.notes.push_back(std::to_string(pes) + " distance PEs: differences " + std::to_string(w.operand) +
                            " b, squarers " + std::to_string(w.operand) + "x" + std::to_string(w.operand) + " in " +
                            (n.res_type == "dsp" ? "DSPs" : "LUTs") + ", sum " + std::to_string(w.sum) + " b (" +
                            i(pe.lut) + " LUT, " + i(pe.ff) + " FF, " + i(pe.dsp) + " DSP a PE)");

        const double cand_bits = (double)(wd + wi);
        r.lut += k.select_lut_per_bit * (double)selects * cand_bits;
        r.ff += k.select_ff_per_bit * (double)(selects + 1) * cand_bits;
        // The output Embedding<2D>, the center's Embedding<D> and the center point.
        r.ff += k.output_ff_per_bit * (3.0 * (double)D * (double)we + (double)wp);
        r.lut += k.base_lut;
        r.ff += k.base_ff;
        return out;
    }
};

}  // namespace

Resources grouper_pe_cost(const kernels::GrouperConfig& c, const ResourceModel& m, const std::string& res_type) {
    const auto& k = m.stage<GrouperCoeffs>("grouper");
    const PeWidths w = pe_widths(c);
    Resources pe;
    pe.lut = 3 * k.sub_lut_per_bit * w.operand + 2 * k.adder_lut_per_bit * w.sum;
    if (res_type == "dsp") pe.dsp = 3 * multiplier_dsps(m.multiplier, w.operand, w.operand);
    else pe.lut += 3 * multiplier_luts(m.multiplier, w.operand, w.operand);
    pe.ff = k.pe_ff_per_bit * (3.0 * w.operand + 3.0 * w.square + w.sum);
    return pe;
}

std::unique_ptr<ResourceModelOf> make_grouper_resources() { return std::make_unique<GrouperResources>(); }

}  // namespace hls4pc::resources
