// glue.hpp: the stages of an exported PointMLP-Lite project that the HLS4PC library has no
// kernel for, written by hls4pc-sim (docs/export-hls.md). Every stream word is L lanes of P
// bits, lane 0 in the low bits (spec section 2); raw bits move between ap_uint and ap_fixed
// through .range(), never reinterpret_cast (no strict-aliasing hazard). Each function is one
// frame, as the library's kernels are.
#ifndef HLS4PC_GLUE_HPP
#define HLS4PC_GLUE_HPP

#include <ap_fixed.h>
#include <ap_int.h>
#include <hls_stream.h>

namespace hls4pc_glue {

// The value whose raw bits are `raw` (Fixed: an ap_fixed / ap_ufixed / ap_int type).
template <typename Fixed, int W>
Fixed from_raw(const ap_uint<W>& raw) {
    Fixed v;
    v.range(W - 1, 0) = raw;
    return v;
}

template <int W, typename Fixed>
ap_uint<W> to_raw(const Fixed& v) {
    return ap_uint<W>(v.range(W - 1, 0));
}

// One stream copied to two (the points to the embedding layer and to the first grouper).
template <unsigned Words, int W>
void split(hls::stream<ap_uint<W> >& in, hls::stream<ap_uint<W> >& out0, hls::stream<ap_uint<W> >& out1) {
    for (unsigned i = 0; i < Words; i++) {
#pragma HLS PIPELINE II=1
        const ap_uint<W> w = in.read();
        out0.write(w);
        out1.write(w);
    }
}

// Data-width conversion, lanes in order: InLanes-lane words to OutLanes-lane words of P-bit
// lanes, through words of LcmLanes = lcm(InLanes, OutLanes) lanes (a pixel's channels are a
// whole number of them). Each LcmLanes word takes max(LcmLanes/InLanes, LcmLanes/OutLanes)
// cycles, as FINN's StreamingDataWidthConverter.
template <unsigned Groups, unsigned InLanes, unsigned OutLanes, unsigned LcmLanes, int P>
void dwc(hls::stream<ap_uint<InLanes * P> >& in, hls::stream<ap_uint<OutLanes * P> >& out) {
    for (unsigned g = 0; g < Groups; g++) {
        ap_uint<LcmLanes * P> buffer = 0;
        for (unsigned i = 0; i < LcmLanes / InLanes; i++) {
#pragma HLS PIPELINE II=1
            buffer((i + 1) * InLanes * P - 1, i * InLanes * P) = in.read();
        }
        for (unsigned o = 0; o < LcmLanes / OutLanes; o++) {
#pragma HLS PIPELINE II=1
            out.write(buffer((o + 1) * OutLanes * P - 1, o * OutLanes * P));
        }
    }
}

// Requantization after an MVAU that emits its accumulator (In_t, RND_ZERO/WRAP as the
// library's Output_t): out = Out_t(x) with Out_t's own quantization and overflow modes.
template <unsigned Words, unsigned Lanes, typename In_t, int InW, typename Out_t, int OutW>
void requant(hls::stream<ap_uint<Lanes * InW> >& in, hls::stream<ap_uint<Lanes * OutW> >& out) {
    for (unsigned i = 0; i < Words; i++) {
#pragma HLS PIPELINE II=1
        const ap_uint<Lanes * InW> w = in.read();
        ap_uint<Lanes * OutW> o = 0;
        for (unsigned l = 0; l < Lanes; l++) {
#pragma HLS UNROLL
            const In_t x = from_raw<In_t, InW>(ap_uint<InW>(w((l + 1) * InW - 1, l * InW)));
            const Out_t y = x;
            o((l + 1) * OutW - 1, l * OutW) = to_raw<OutW>(y);
        }
        out.write(o);
    }
}

// Residual add (PointMLP's skip connection): out = Out_t(a + b), the sum exact before the
// one conversion.
template <unsigned Words, unsigned Lanes, typename A_t, int AW, typename B_t, int BW, typename Out_t, int OutW>
void residual_add(hls::stream<ap_uint<Lanes * AW> >& in_a, hls::stream<ap_uint<Lanes * BW> >& in_b,
                  hls::stream<ap_uint<Lanes * OutW> >& out) {
    for (unsigned i = 0; i < Words; i++) {
#pragma HLS PIPELINE II=1
        const ap_uint<Lanes * AW> wa = in_a.read();
        const ap_uint<Lanes * BW> wb = in_b.read();
        ap_uint<Lanes * OutW> o = 0;
        for (unsigned l = 0; l < Lanes; l++) {
#pragma HLS UNROLL
            const A_t a = from_raw<A_t, AW>(ap_uint<AW>(wa((l + 1) * AW - 1, l * AW)));
            const B_t b = from_raw<B_t, BW>(ap_uint<BW>(wb((l + 1) * BW - 1, l * BW)));
            const Out_t y = a + b;
            o((l + 1) * OutW - 1, l * OutW) = to_raw<OutW>(y);
        }
        out.write(o);
    }
}

// Top-NumTop class labels of each score vector, best first, as FINN's LabelSelect_Batch:
// topval ascending (topval[NumTop-1] the best), a score enters at the highest place whose
// value is strictly smaller (ties keep the earlier class).
template <unsigned Vectors, unsigned Classes, unsigned PE, unsigned NumTop, typename In_t, int InW, bool Signed,
          int LabelBits>
void label_select(hls::stream<ap_uint<PE * InW> >& in, hls::stream<ap_uint<LabelBits> >& out) {
    for (unsigned v = 0; v < Vectors; v++) {
        In_t topval[NumTop];
        ap_uint<LabelBits> toplabel[NumTop];
#pragma HLS ARRAY_PARTITION variable=topval complete
#pragma HLS ARRAY_PARTITION variable=toplabel complete
        // The format's smallest value: raw 100...0 when signed, 0 when not (Signed: the
        // format's sign, which ap_fixed_base does not name).
        const In_t lowest = from_raw<In_t, InW>(Signed ? ap_uint<InW>(ap_uint<InW>(1) << (InW - 1)) : ap_uint<InW>(0));
        for (unsigned i = 0; i < NumTop; i++) {
#pragma HLS UNROLL
            topval[i] = lowest;
            toplabel[i] = 0;
        }
        for (unsigned w = 0; w < Classes / PE; w++) {
#pragma HLS PIPELINE II=1
            const ap_uint<PE * InW> word = in.read();
            for (unsigned pe = 0; pe < PE; pe++) {
                const In_t val = from_raw<In_t, InW>(ap_uint<InW>(word((pe + 1) * InW - 1, pe * InW)));
                const unsigned idx = w * PE + pe;
                for (unsigned i = 0; i < NumTop; i++) {
#pragma HLS UNROLL
                    if (!(val > topval[i])) continue;
                    if (i + 1 < NumTop && val > topval[i + 1]) {
                        topval[i] = topval[i + 1];
                        toplabel[i] = toplabel[i + 1];
                    } else {
                        topval[i] = val;
                        toplabel[i] = idx;
                    }
                }
            }
        }
        for (unsigned t = 0; t < NumTop; t++) {
#pragma HLS PIPELINE II=1
            out.write(toplabel[NumTop - 1 - t]);
        }
    }
}

// An output nothing reads (the last grouper's centres): read so the producer never blocks.
template <unsigned Words, int W>
void discard(hls::stream<ap_uint<W> >& in) {
    for (unsigned i = 0; i < Words; i++) {
#pragma HLS PIPELINE II=1
        in.read();
    }
}

// The library's grouper speaks Point<WL,IWL> and Embedding<D> (ap_fixed<32,16> values); the
// pipeline's streams are packed words: points x low, then y, then z; features D lanes of
// Feat_t. A feature format inside ap_fixed<32,16> converts there and back exactly.
template <unsigned Points, int WL, int IWL>
void words_to_points(hls::stream<ap_uint<3 * WL> >& in, hls::stream<Point<WL, IWL> >& out) {
    for (unsigned i = 0; i < Points; i++) {
#pragma HLS PIPELINE II=1
        const ap_uint<3 * WL> w = in.read();
        Point<WL, IWL> p;
        p.x = from_raw<ap_fixed<WL, IWL>, WL>(ap_uint<WL>(w(WL - 1, 0)));
        p.y = from_raw<ap_fixed<WL, IWL>, WL>(ap_uint<WL>(w(2 * WL - 1, WL)));
        p.z = from_raw<ap_fixed<WL, IWL>, WL>(ap_uint<WL>(w(3 * WL - 1, 2 * WL)));
        out.write(p);
    }
}

template <unsigned Points, int WL, int IWL>
void points_to_words(hls::stream<Point<WL, IWL> >& in, hls::stream<ap_uint<3 * WL> >& out) {
    for (unsigned i = 0; i < Points; i++) {
#pragma HLS PIPELINE II=1
        const Point<WL, IWL> p = in.read();
        ap_uint<3 * WL> w;
        w(WL - 1, 0) = to_raw<WL>(p.x);
        w(2 * WL - 1, WL) = to_raw<WL>(p.y);
        w(3 * WL - 1, 2 * WL) = to_raw<WL>(p.z);
        out.write(w);
    }
}

template <unsigned Vectors, int D, typename Feat_t, int FW>
void words_to_embeddings(hls::stream<ap_uint<D * FW> >& in, hls::stream<Embedding<D> >& out) {
    for (unsigned i = 0; i < Vectors; i++) {
#pragma HLS PIPELINE II=1
        const ap_uint<D * FW> w = in.read();
        Embedding<D> e;
        for (int d = 0; d < D; d++) {
#pragma HLS UNROLL
            e.data[d] = from_raw<Feat_t, FW>(ap_uint<FW>(w((d + 1) * FW - 1, d * FW)));
        }
        out.write(e);
    }
}

template <unsigned Vectors, int D, typename Feat_t, int FW>
void embeddings_to_words(hls::stream<Embedding<D> >& in, hls::stream<ap_uint<D * FW> >& out) {
    for (unsigned i = 0; i < Vectors; i++) {
#pragma HLS PIPELINE II=1
        const Embedding<D> e = in.read();
        ap_uint<D * FW> w;
        for (int d = 0; d < D; d++) {
#pragma HLS UNROLL
            const Feat_t v = e.data[d];
            w((d + 1) * FW - 1, d * FW) = to_raw<FW>(v);
        }
        out.write(w);
    }
}

}  // namespace hls4pc_glue

#endif
