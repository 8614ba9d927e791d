#include "kernels/mvau_int16.hpp"

#include <immintrin.h>

#include <algorithm>
#include <cstring>

#include "util/cpu_isa.hpp"

namespace hls4pc::kernels::detail {

bool int16_gemm_supported() { return util::isa_usable(util::CpuIsa::Avx2); }

void Int16Gemm::pack(const std::int64_t* m, int cin, int cout) {
    c_in = cin;
    c_out = cout;
    k2 = (cin + 1) / 2;
    tiles = (cout + 7) / 8;
    w.assign((std::size_t)tiles * k2 * 16, 0);
    for (int o = 0; o < cout; ++o) {
        const int t = o / 8, lane = o % 8;
        for (int c = 0; c < cin; ++c)
            w[(((std::size_t)t * k2 + (std::size_t)(c / 2)) * 8 + (std::size_t)lane) * 2 + (std::size_t)(c % 2)] =
                (std::int16_t)m[(std::size_t)o * cin + c];
    }
}

namespace {

// R pixels x T tiles of 8 outputs: R*T int32 accumulators (with T weight vectors and one
// broadcast, within AVX2's 16 registers for R*T + T + 1 <= 16), all k2 pairs.
template <int R, int T>
__attribute__((target("avx2"))) inline void block(const Int16Gemm& g, const std::int16_t* x, std::size_t xs,
                                                  int tile0, std::int32_t* y, std::size_t ys) {
    __m256i acc[R][T];
    for (int r = 0; r < R; ++r)
        for (int t = 0; t < T; ++t) acc[r][t] = _mm256_setzero_si256();
    const std::int16_t* wb[T];
    for (int t = 0; t < T; ++t) wb[t] = g.w.data() + (std::size_t)(tile0 + t) * g.k2 * 16;
    for (int k = 0; k < g.k2; ++k) {
        __m256i b[T];
        for (int t = 0; t < T; ++t) b[t] = _mm256_loadu_si256((const __m256i*)(wb[t] + (std::size_t)k * 16));
        for (int r = 0; r < R; ++r) {
            std::int32_t pair;
            std::memcpy(&pair, x + (std::size_t)r * xs + (std::size_t)k * 2, 4);
            const __m256i a = _mm256_set1_epi32(pair);
            for (int t = 0; t < T; ++t) acc[r][t] = _mm256_add_epi32(acc[r][t], _mm256_madd_epi16(a, b[t]));
        }
    }
    for (int t = 0; t < T; ++t) {
        const int o0 = (tile0 + t) * 8;
        const int lanes = std::min(8, g.c_out - o0);
        for (int r = 0; r < R; ++r) {
            std::int32_t* dst = y + (std::size_t)r * ys + o0;
            if (lanes == 8) {
                _mm256_storeu_si256((__m256i*)dst, acc[r][t]);
            } else {
                alignas(32) std::int32_t tmp[8];
                _mm256_store_si256((__m256i*)tmp, acc[r][t]);
                std::memcpy(dst, tmp, (std::size_t)lanes * 4);
            }
        }
    }
}

template <int R>
__attribute__((target("avx2"))) void row_block(const Int16Gemm& g, const std::int16_t* x, std::size_t xs,
                                               std::int32_t* y, std::size_t ys) {
    int t = 0;
    for (; t + 3 <= g.tiles; t += 3) block<R, 3>(g, x, xs, t, y, ys);
    switch (g.tiles - t) {
        case 2: block<R, 2>(g, x, xs, t, y, ys); break;
        case 1: block<R, 1>(g, x, xs, t, y, ys); break;
        default: break;
    }
}

}  // namespace

void Int16Gemm::run(const std::int16_t* x, std::size_t pixels, std::int32_t* y) const {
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
