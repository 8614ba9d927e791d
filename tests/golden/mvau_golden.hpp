// Golden MVAU (spec section 3) in SystemC sc_fix, written from the spec's loop order:
// per pixel and neuron fold nf, PE accumulators; for sf, for simd: mul = Q_Mul(x*w),
// acc = Q_Acc(acc + mul); conv: acc = Q_Acc(acc + Q_Acc(bias)) at the end; fc: acc starts at
// Q_Acc(bias); out = Q_Out(acc). Weights come from the plain C_out x C_in matrix (never the
// simulator's memories); the input is the replicated stream (pixel, nf, channel).
#pragma once

#include <cstdint>
#include <vector>

#include "golden/golden_format.hpp"

namespace golden {

struct MvauSpec {
    bool fc = false;
    int cin = 0, cout = 0, pe = 1, simd = 1;
    Fmt input, weight, bias, mul, acc, output;
};

struct MvauResult {
    std::vector<std::int64_t> out;  // pixels x cout
    std::uint64_t mul = 0, acc = 0, bias = 0, output = 0;
};

// replicated[(p*NF + nf)*cin + c] is the input value the MAC sees for fold nf of pixel p.
inline MvauResult mvau(const MvauSpec& s, const std::vector<std::int64_t>& matrix,
                       const std::vector<std::int64_t>& bias, const std::vector<std::int64_t>& replicated) {
    const int NF = s.cout / s.pe, SF = s.cin / s.simd;
    const std::size_t pixels = replicated.size() / ((std::size_t)NF * s.cin);
    MvauResult r;
    r.out.assign(pixels * s.cout, 0);
    Target mulT = target(s.mul), accT = target(s.acc), outT = target(s.output);
    for (std::size_t p = 0; p < pixels; ++p) {
        for (int nf = 0; nf < NF; ++nf) {
            std::vector<std::int64_t> mac(s.pe, 0);  // raws of Acc
            if (s.fc)
                for (int pe = 0; pe < s.pe; ++pe)
                    mac[pe] = assign_counted(accT, val(bias[nf * s.pe + pe], s.bias), r.bias);
            const std::int64_t* word = replicated.data() + ((std::size_t)p * NF + nf) * s.cin;
            for (int sf = 0; sf < SF; ++sf) {
                for (int pe = 0; pe < s.pe; ++pe) {
                    const int o = nf * s.pe + pe;
                    for (int simd = 0; simd < s.simd; ++simd) {
                        const int c = sf * s.simd + simd;
                        const sc_dt::sc_fxval x = val(word[c], s.input);
                        const sc_dt::sc_fxval w = val(matrix[(std::size_t)o * s.cin + c], s.weight);
                        const std::int64_t m = assign_counted(mulT, x * w, r.mul);
                        mac[pe] = assign_counted(accT, val(mac[pe], s.acc) + val(m, s.mul), r.acc);
                    }
                }
                if (sf == SF - 1) {
                    for (int pe = 0; pe < s.pe; ++pe) {
                        const int o = nf * s.pe + pe;
                        if (!s.fc) {
                            const std::int64_t b = assign_counted(accT, val(bias[o], s.bias), r.bias);
                            mac[pe] = assign_counted(accT, val(mac[pe], s.acc) + val(b, s.acc), r.acc);
                        }
                        r.out[p * s.cout + o] = assign_counted(outT, val(mac[pe], s.acc), r.output);
                        mac[pe] = 0;
                    }
                }
            }
        }
    }
    return r;
}

}  // namespace golden
