#include "check/library_compat.hpp"

#include <algorithm>

#include "fixed/library_modes.hpp"
#include "util/error.hpp"

namespace hls4pc::check {

const char* compat_name(Compat c) {
    switch (c) {
        case Compat::Library: return "library";
        case Compat::Glue: return "glue";
        case Compat::Inexpressible: return "inexpressible";
    }
    return "?";
}

std::size_t CompatReport::count(Compat c) const {
    return (std::size_t)std::count_if(stages.begin(), stages.end(), [c](const StageCompat& s) { return s.level == c; });
}

namespace {

// How a format reaches the kernel: as a stream's lanes (bits reinterpreted as the type), as
// raws in a memory (weights, bias), or by a conversion the kernel makes (Mul_t, Acc_t,
// Output_t). A negative-integer-bit format in memory is exported widened, which keeps its
// values; a stream's lanes would change width; a conversion into the widened type would no
// longer wrap as the format does, unless it can neither round nor overflow.
enum class Use { Stream, Stored, Converted };

struct Checker {
    StageCompat& s;
    int max_w;
    void add(Compat level, std::string what, std::string remedy) {
        s.reasons.push_back({level, std::move(what), std::move(remedy)});
        s.level = std::max(s.level, level);
    }
    // The library's kernels type every value ap_fixed<W, I, AP_RND_ZERO, AP_WRAP> from `short
    // unsigned` W and I (nn.hpp). A format's modes only matter where a value is converted into
    // it and may round (`rounds`) or overflow (`overflows`); raw bits keep theirs.
    void library_fixed(const std::string& role, const fx::Format& f, const std::string& type_name, Use use,
                       bool rounds = false, bool overflows = false) {
        const std::string lacking = fx::library_modes_lacking(f, rounds, overflows);
        if (!lacking.empty())
            add(Compat::Inexpressible,
                role + " format " + f.str() + ": " + lacking + "; " + s.function + "'s " + type_name +
                    " is ap_fixed<W,I,AP_RND_ZERO,AP_WRAP>",
                role == "output" && s.kind == "mvau"
                    ? "library: requant (the default) emits the accumulator and converts in a <layer>.requant stage; "
                      "or the library's modes in the output format"
                    : "the library's modes (AP_RND_ZERO, AP_WRAP) in this format");
        if (f.int_bits < 0) {
            const std::string widened =
                std::string(f.is_signed ? "ap_fixed<" : "ap_ufixed<") + std::to_string(f.width - f.int_bits) + ",0>";
            const std::string what = role + " format " + f.str() + ": negative integer bits; " + s.function +
                                     "'s integer-bit parameters are short unsigned";
            if (use == Use::Stored || (use == Use::Converted && !rounds && !overflows))
                add(Compat::Glue, what, "exported as the equal-valued " + widened + " widening (exact)");
            else if (use == Use::Converted)
                add(Compat::Inexpressible, what + "; the conversion into it may round or overflow",
                    "a format with I >= 0 (the widened " + widened + " would not wrap as the format does)");
            else
                add(Compat::Inexpressible, what + "; its stream lanes are " + std::to_string(f.width) + " bits",
                    "a stream format with I >= 0");
        }
        if (!f.is_signed)
            add(Compat::Inexpressible,
                role + " format " + f.str() + ": unsigned; " + s.function + " types it signed ap_fixed",
                "a signed format one bit wider (ap_fixed<" + std::to_string(f.width + 1) + "," +
                    std::to_string(f.int_bits + 1) + ">)");
    }
    // A stream word wider than the vendor headers' default AP_INT_MAX_W needs the project to
    // raise it (a build setting, not a kernel change).
    void word(const std::string& what, int bits) {
        if (bits > max_w)
            add(Compat::Glue,
                what + " is " + std::to_string(bits) + " bits, wider than AP_INT_MAX_W " + std::to_string(max_w),
                "#define AP_INT_MAX_W " + std::to_string(bits) + " before the ap_types headers (up to 32768)");
    }
};

void check_mvau(Checker& c, const kernels::MvauConfig& m) {
    c.s.function = m.variant == kernels::MvauVariant::Fc ? "FCMac" : "Conv1D_pointwise_mac";
    // Input, weights and bias arrive as raw bits; the product is converted into Mul_t, every
    // sum into Acc_t (bounded by C_in products and the bias), the result into Output_t.
    const fx::Format product = fx::Format::make(m.input.width + m.weight.width, m.input.int_bits + m.weight.int_bits, true);
    c.library_fixed("input", m.input, "Input_t", Use::Stream);
    c.library_fixed("weight", m.weight, "Weights_t", Use::Stored);
    c.library_fixed("bias", m.bias, "Bias_t", Use::Stored);
    c.library_fixed("mul", m.mul, "Mul_t", Use::Converted, fx::conversion_rounds(product, m.mul),
                    fx::conversion_overflows(product, m.mul));
    c.library_fixed("acc", m.acc, "Acc_t", Use::Converted,
                    fx::conversion_rounds(m.mul, m.acc) || fx::conversion_rounds(m.bias, m.acc),
                    fx::accumulation_overflows(m.mul, (std::uint64_t)m.in_channels, m.bias, m.acc));
    c.library_fixed("output", m.output, "Output_t", Use::Converted, fx::conversion_rounds(m.acc, m.output),
                    fx::conversion_overflows(m.acc, m.output));
}

}  // namespace

CompatReport library_compatibility(const graph::Graph& g, int ap_int_max_w) {
    CompatReport r;
    for (const auto& n : g.stages) {
        StageCompat s;
        s.stage = n.name;
        s.kind = n.kind();
        Checker c{s, ap_int_max_w};
        if (const auto* m = std::get_if<kernels::MvauConfig>(&n.config)) {
            check_mvau(c, *m);
        } else if (const auto* re = std::get_if<kernels::ReluConfig>(&n.config)) {
            s.function = "Relu1D";
            c.library_fixed("input", re->input, "Input_t", Use::Stream);
            c.library_fixed("output", re->output, "Output_t", Use::Converted, fx::conversion_rounds(re->input, re->output),
                            fx::conversion_overflows(re->input, re->output));
        } else if (const auto* p = std::get_if<kernels::MaxPoolConfig>(&n.config)) {
            s.function = "MaxPool1D";
            c.library_fixed("input", p->input, "Input_t", Use::Stream);
            c.library_fixed("output", p->output, "Output_t", Use::Converted, fx::conversion_rounds(p->input, p->output),
                            fx::conversion_overflows(p->input, p->output));
            if (p->input.width != p->output.width)
                c.add(Compat::Inexpressible,
                      "input " + std::to_string(p->input.width) + " bits, output " + std::to_string(p->output.width) +
                          ": MaxPool1D packs output lanes at input-width offsets (spec section 10)",
                      "equal input and output widths");
            const int w = p->window;
            if (w > 2) {
                if ((w & (w - 1)) == 0)
                    c.add(Compat::Glue,
                          "window " + std::to_string(w) + ": MaxPool1D reduces pairs; a chain of " +
                              std::to_string(__builtin_ctz((unsigned)w)) + " MaxPool1D builds it",
                          "");
                else
                    c.add(Compat::Inexpressible,
                          "window " + std::to_string(w) + ": not a power of two, no chain of pairwise MaxPool1D builds it",
                          "a power-of-two window, or a glue pool");
            }
        } else if (const auto* gr = std::get_if<kernels::GrouperConfig>(&n.config)) {
            if (gr->sampling == kernels::Sampling::URS && gr->sort == kernels::KnnSort::Selection) s.function = "grouper_urs";
            else if (gr->sampling == kernels::Sampling::FPS && gr->sort == kernels::KnnSort::Selection) s.function = "grouper_fps";
            else
                c.add(Compat::Inexpressible, "insertion-sort kNN: the library's groupers sort by selection",
                      "knn_sort: selection");
            // Embedding<D> holds ap_fixed<32,16>: a feature format inside it converts there and back
            // exactly (glue around the grouper); one that does not fit is lost.
            for (const fx::Format& f : {gr->feature, gr->output_format()}) {
                const bool same = f.width == 32 && f.int_bits == 16 && f.is_signed;
                const int ib = f.int_bits + (f.is_signed ? 0 : 1);
                const bool fits = ib <= 16 && f.frac_bits() <= 16;
                if (same) continue;
                if (fits)
                    c.add(Compat::Glue,
                          "features " + f.str() + ": Embedding<D> holds ap_fixed<32,16>; converted there and back exactly",
                          "");
                else
                    c.add(Compat::Inexpressible,
                          "features " + f.str() + ": do not fit Embedding<D>'s ap_fixed<32,16> (integer or fraction bits > 16)",
                          "a feature format within ap_fixed<32,16>, or change Embedding");
                break;
            }
            if (gr->distance.format.width != 32 || gr->distance.format.int_bits != 22 || gr->distance.INF != 1e4)
                c.add(Compat::Inexpressible,
                      "distance " + gr->distance.format.str() + ", INF " + std::to_string(gr->distance.INF) +
                          ": the library's acc_t is ap_fixed<32,22>, INF 1e4",
                      "knn: {distance: ap_fixed<32,22>, inf: 10000}");
            if (gr->sampling == kernels::Sampling::URS &&
                (gr->lfsr.seed != 42 || gr->lfsr.taps != std::vector<int>{0, 2, 3, 5}))
                c.add(Compat::Inexpressible, "LFSR seed " + std::to_string(gr->lfsr.seed) +
                                                 " / taps: grouper_urs hard-codes seed 42 and taps 0, 2, 3, 5",
                      "lfsr: {seed: 42, taps: [0, 2, 3, 5]}");
        } else if (const auto* q = std::get_if<kernels::RequantConfig>(&n.config)) {
            c.add(Compat::Glue,
                  "converts the accumulator " + q->input.str() + " into " + q->output.str() +
                      " (glue written for the project: the library's Output_t converts with AP_RND_ZERO/AP_WRAP only)",
                  "");
        } else {
            // split, add, dwc, label select: the library has no kernel; FINN-style glue builds them.
            c.add(Compat::Glue, "no library kernel for " + s.kind + " (glue: written for the project)", "");
        }
        for (std::size_t p = 0; p < n.outputs.size(); ++p)
            if (n.outputs[p] >= 0) {
                const auto& ch = g.channels[n.outputs[p]];
                c.word("output " + std::to_string(p) + " word (" + std::to_string(ch.lanes) + " lanes x " +
                           std::to_string(ch.format.width) + " bits)",
                       ch.lanes * ch.format.width);
            }
        r.stages.push_back(std::move(s));
    }
    return r;
}

void require_expressible(const CompatReport& r, const std::string& where) {
    std::string msg;
    std::size_t n = 0;
    const std::size_t kListed = 8;  // the rest are counted: 28 MVAUs of one reason say nothing new
    for (const auto& s : r.stages) {
        if (s.level != Compat::Inexpressible) continue;
        if (++n > kListed) continue;
        for (const auto& reason : s.reasons) {
            if (reason.level != Compat::Inexpressible) continue;
            msg += "\n  stage '" + s.stage + "' (" + (s.function.empty() ? s.kind : s.function) + "): " + reason.what;
            if (!reason.remedy.empty()) msg += "; remedy: " + reason.remedy;
        }
    }
    if (n > kListed)
        msg += "\n  ... and " + std::to_string(n - kListed) +
               " more (with library: requant or any, run and estimate list them all)";
    if (n)
        throw InputError(where + ": library: strict: " + std::to_string(n) + " stage" + (n == 1 ? "" : "s") +
                         " the published library cannot build as written (docs/library-compat.md; library: requant "
                         "inserts requant stages, library: any simulates the formats as given):" + msg);
}

void enforce_strict_library(const graph::Graph& g, const std::string& where) {
    if (g.library == graph::LibraryMode::Strict) require_expressible(library_compatibility(g), where);
}

}  // namespace hls4pc::check
