#include "kernels/mvau_int8.hpp"

#include <immintrin.h>

#include <algorithm>
#include <cstring>

#include "util/cpu_isa.hpp"

namespace hls4pc::kernels::detail {

bool int8_gemm_supported() { return util::isa_usable(util::CpuIsa::Avx512Vnni); }

void Int8Gemm::pack(const std::int64_t* m, int cin, int cout, bool signed_input) {
    c_in = cin;
    c_out = cout;
    k4 = (cin + 3) / 4;
    tiles = (cout + 15) / 16;
    x_bias = signed_input ? 128 : 0;
    w.assign((std::size_t)tiles * k4 * 64, 0);
    corr.assign((std::size_t)tiles * 16, 0);
    for (int o = 0; o < cout; ++o) {
        const int t = o / 16, lane = o % 16;
        std::int64_t sum = 0;
        for (int c = 0; c < cin; ++c) {
            const std::int64_t v = m[(std::size_t)o * cin + c];
            w[(((std::size_t)t * k4 + (std::size_t)(c / 4)) * 16 + (std::size_t)lane) * 4 + (std::size_t)(c % 4)] =
                (std::int8_t)v;
            sum += v;
        }
        corr[(std::size_t)o] = (std::int32_t)(x_bias * sum);
    }
}

namespace {

// R pixels x T tiles of 16 outputs: R*T int32 accumulators, all k4 groups.
template <int R, int T>
__attribute__((target("avx512f,avx512bw,avx512vnni"))) inline void block(const Int8Gemm& g, const std::uint8_t* x,
                                                                           std::size_t xs, int tile0, std::int32_t* y,
                                                                           std::size_t ys) {
    __m512i acc[R][T];
    for (int r = 0; r < R; ++r)
        for (int t = 0; t < T; ++t) acc[r][t] = _mm512_setzero_si512();
    const std::int8_t* wb[T];
    for (int t = 0; t < T; ++t) wb[t] = g.w.data() + (std::size_t)(tile0 + t) * g.k4 * 64;
    for (int k = 0; k < g.k4; ++k) {
        __m512i b[T];
        for (int t = 0; t < T; ++t) b[t] = _mm512_loadu_si512((const void*)(wb[t] + (std::size_t)k * 64));
        for (int r = 0; r < R; ++r) {
            std::int32_t four;
            std::memcpy(&four, x + (std::size_t)r * xs + (std::size_t)k * 4, 4);
            const __m512i a = _mm512_set1_epi32(four);
            for (int t = 0; t < T; ++t) acc[r][t] = _mm512_dpbusd_epi32(acc[r][t], a, b[t]);
        }
    }
    for (int t = 0; t < T; ++t) {
        const int o0 = (tile0 + t) * 16;
        const int lanes = std::min(16, g.c_out - o0);
        const __mmask16 mask = (__mmask16)((1u << lanes) - 1);
        const __m512i corr = _mm512_loadu_si512((const void*)(g.corr.data() + o0));
        for (int r = 0; r < R; ++r)
            _mm512_mask_storeu_epi32((void*)(y + (std::size_t)r * ys + o0), mask, _mm512_sub_epi32(acc[r][t], corr));
    }
}

template <int R>
__attribute__((target("avx512f,avx512bw,avx512vnni"))) void row_block(const Int8Gemm& g, const std::uint8_t* x,
                                                                       std::size_t xs, std::int32_t* y,
                                                                       std::size_t ys) {
    int t = 0;
    for (; t + 4 <= g.tiles; t += 4) block<R, 4>(g, x, xs, t, y, ys);
    switch (g.tiles - t) {
        case 3: block<R, 3>(g, x, xs, t, y, ys); break;
        case 2: block<R, 2>(g, x, xs, t, y, ys); break;
        case 1: block<R, 1>(g, x, xs, t, y, ys); break;
        default: break;
    }
}

}  // namespace

void Int8Gemm::run(const std::uint8_t* x, std::size_t pixels, std::int32_t* y) const {
    const std::size_t xs = x_stride(), ys = (std::size_t)c_out;
    std::size_t p = 0;
    for (; p + 4 <= pixels; p += 4) row_block<4>(*this, x + p * xs, xs, y + p * ys, ys);
    switch (pixels - p) {
        case 3: row_block<3>(*this, x + p * xs, xs, y + p * ys, ys); break;
        case 2: row_block<2>(*this, x + p * xs, xs, y + p * ys, ys); break;
        case 1: row_block<1>(*this, x + p * xs, xs, y + p * ys, ys); break;
        default: break;
    }
}

}  // namespace hls4pc::kernels::detail
