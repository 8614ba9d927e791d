// Golden ReLU, requant, residual add, max-pools and label select (spec section 4; FINN LabelSelect)
// in SystemC sc_fix / sc_fxval, written from the definitions. Values are compared as
// sc_fxval (never as raws), conversions are sc_fix assignments.
#pragma once

#include <algorithm>
#include <cstdint>
#include <numeric>
#include <vector>

#include "golden/golden_format.hpp"

namespace golden {

struct Converted {
    std::vector<std::int64_t> out;
    std::uint64_t overflows = 0;
};

// out = x < 0 ? 0 : Q_Out(x)
inline Converted relu(const std::vector<std::int64_t>& in, const Fmt& fin, const Fmt& fout) {
    Converted r;
    Target t = target(fout);
    for (std::int64_t raw : in) {
        const sc_dt::sc_fxval x = val(raw, fin);
        if (x < sc_dt::sc_fxval(0))
            r.out.push_back(t.assign(sc_dt::sc_fxval(0)));
        else
            r.out.push_back(assign_counted(t, x, r.overflows));
    }
    return r;
}

// out = Q_Out(x): an sc_fix assignment per value (the requant stage)
inline Converted requant(const std::vector<std::int64_t>& in, const Fmt& fin, const Fmt& fout) {
    Converted r;
    Target t = target(fout);
    for (std::int64_t raw : in) r.out.push_back(assign_counted(t, val(raw, fin), r.overflows));
    return r;
}

// out = Q_Out(a + b)
inline Converted add(const std::vector<std::int64_t>& a, const Fmt& fa, const std::vector<std::int64_t>& b,
                     const Fmt& fb, const Fmt& fout) {
    Converted r;
    Target t = target(fout);
    for (std::size_t i = 0; i < a.size(); ++i) r.out.push_back(assign_counted(t, val(a[i], fa) + val(b[i], fb), r.overflows));
    return r;
}

// MaxPool1D: pixel pairs (buffered, new); out = (new > buffered) ? new : buffered, then Q_Out.
// A trailing odd pixel produces nothing.
inline Converted maxpool_pairwise(const std::vector<std::int64_t>& in, int channels, const Fmt& fin,
                                  const Fmt& fout) {
    Converted r;
    Target t = target(fout);
    const std::size_t pixels = in.size() / channels;
    for (std::size_t p = 0; p + 1 < pixels; p += 2)
        for (int c = 0; c < channels; ++c) {
            const sc_dt::sc_fxval buffered = val(in[p * channels + c], fin);
            const sc_dt::sc_fxval incoming = val(in[(p + 1) * channels + c], fin);
            r.out.push_back(assign_counted(t, incoming > buffered ? incoming : buffered, r.overflows));
        }
    return r;
}

// Max over each run of k pixels, then Q_Out.
inline Converted maxpool_windowed(const std::vector<std::int64_t>& in, int channels, int k, const Fmt& fin,
                                  const Fmt& fout) {
    Converted r;
    Target t = target(fout);
    const std::size_t pixels = in.size() / channels;
    for (std::size_t p0 = 0; p0 < pixels; p0 += k)
        for (int c = 0; c < channels; ++c) {
            sc_dt::sc_fxval m = val(in[p0 * channels + c], fin);
            for (int i = 1; i < k; ++i) {
                const sc_dt::sc_fxval v = val(in[(p0 + i) * channels + c], fin);
                if (v > m) m = v;
            }
            r.out.push_back(assign_counted(t, m, r.overflows));
        }
    return r;
}

// LabelSelect, stated as a sort: the classes whose score is above the format's minimum,
// ordered by score (descending) and, among equal scores, by index (ascending); the first
// `top` of them, padded with label 0.
inline std::vector<std::int64_t> label_select(const std::vector<std::int64_t>& in, int classes, int top,
                                              const Fmt& fin) {
    std::vector<std::int64_t> out;
    const sc_dt::sc_fxval lowest =
        fin.is_signed ? -value_of(std::int64_t(1) << (fin.w - 1), fin.frac()) : sc_dt::sc_fxval(0);
    for (std::size_t v0 = 0; v0 < in.size(); v0 += classes) {
        std::vector<int> idx;
        for (int i = 0; i < classes; ++i)
            if (val(in[v0 + i], fin) > lowest) idx.push_back(i);
        std::stable_sort(idx.begin(), idx.end(),
                         [&](int a, int b) { return val(in[v0 + a], fin) > val(in[v0 + b], fin); });
        for (int t = 0; t < top; ++t) out.push_back(t < (int)idx.size() ? idx[t] : 0);
    }
    return out;
}

}  // namespace golden
