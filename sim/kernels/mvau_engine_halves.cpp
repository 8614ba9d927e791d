// MvauEngine::run_shared_halves: a grouper's [neighbour | center] rows, each distinct half
// multiplied once (kernels/mvau_engine.hpp says when that gives the same integers).
#include <algorithm>
#include <cstring>

#include "kernels/mvau_engine.hpp"

namespace hls4pc::kernels {

template <class T>
bool MvauEngine::pack_half(const std::int64_t* in, const std::vector<std::uint32_t>& reps, std::size_t c0,
                           std::size_t stride, std::int64_t offset, std::vector<T>& x) const {
    const std::size_t C_in = (std::size_t)cfg_.in_channels, H = C_in / 2;
    if (x.size() < reps.size() * stride) x.resize(reps.size() * stride);
    const std::int64_t lo = cfg_.input.min_raw(), hi = cfg_.input.max_raw();
    std::int64_t mn = lo, mx = hi;
    for (std::size_t j = 0; j < reps.size(); ++j) {
        const std::int64_t* src = in + (std::size_t)reps[j] * C_in + c0;
        T* t = x.data() + j * stride;
        for (std::size_t c = 0; c < H; ++c) {
            const std::int64_t v = src[c];
            mn = v < mn ? v : mn;
            mx = v > mx ? v : mx;
            t[c] = (T)(v + offset);  // exact for every raw of Input, as in run_integer
        }
    }
    return mn >= lo && mx <= hi;
}

template <class T, class Kernel>
bool MvauEngine::run_halves_with(const std::array<Kernel, 2>& k, std::vector<T>& x, std::int64_t offset,
                                 const Frame& in, const std::vector<std::uint32_t>& left_key,
                                 const std::vector<std::uint32_t>& right_key, std::size_t rows, Frame& out,
                                 MvauCounters& cnt) {
    const std::size_t C_in = (std::size_t)cfg_.in_channels, C_out = (std::size_t)cfg_.out_channels;
    const std::size_t H = C_in / 2;
    const std::vector<std::uint32_t>* keys[2] = {&left_key, &right_key};
    // The GEMM of each half's distinct rows, then every row's two sums added.
    for (int h = 0; h < 2; ++h) {
        if (!pack_half(in.data(), rep_row_[h], (std::size_t)h * H, k[h].x_stride(), offset, x)) return false;
        auto& y = y_half_[h];
        if (y.size() < rep_row_[h].size() * C_out) y.resize(rep_row_[h].size() * C_out);
        k[h].run(x.data(), rep_row_[h].size(), y.data());
    }
    // Every row's two sums added, a chunk of rows at a time (converted while in L1).
    std::int64_t* o = output_rows(out, rows);
    const std::size_t chunk = chunk_rows();
    if (y_i32_.size() < chunk * C_out) y_i32_.resize(chunk * C_out);
    for (std::size_t r0 = 0; r0 < rows; r0 += chunk) {
        const std::size_t n = std::min(chunk, rows - r0);
        for (std::size_t r = r0; r < r0 + n; ++r) {
            const std::int32_t* a = y_half_[0].data() + (std::size_t)dense_[0][(*keys[0])[r]] * C_out;
            const std::int32_t* b = y_half_[1].data() + (std::size_t)dense_[1][(*keys[1])[r]] * C_out;
            std::int32_t* y = y_i32_.data() + (r - r0) * C_out;
            for (std::size_t c = 0; c < C_out; ++c) y[c] = a[c] + b[c];
        }
        finish_outputs(y_i32_.data(), r0, n, o, cnt);
    }
    return true;
}

void MvauEngine::run_shared_halves(const Frame& in, const std::vector<std::uint32_t>& left_key, std::size_t left_keys,
                                   const std::vector<std::uint32_t>& right_key, std::size_t right_keys, Frame& out,
                                   MvauCounters* counters) {
    const std::size_t C_in = (std::size_t)cfg_.in_channels, H = C_in / 2;
    const std::size_t rows = C_in ? in.size() / C_in : 0;
    last_shared_ = 0;
    auto plain = [&] { run(in, out, counters); };
    if (!halves_ || &in == &out || rows == 0 || in.size() != rows * C_in || left_key.size() != rows ||
        right_key.size() != rows)
        return plain();
    // The first row of each key is its half's representative; every other row must hold the
    // same half, value for value, or nothing is shared (the keys are a hint, not a promise).
    const std::vector<std::uint32_t>* keys[2] = {&left_key, &right_key};
    const std::size_t key_count[2] = {left_keys, right_keys};
    constexpr std::uint32_t kNone = 0xffffffffu;
    for (int h = 0; h < 2; ++h) {
        dense_[h].assign(key_count[h], kNone);
        rep_row_[h].clear();
        for (std::size_t r = 0; r < rows; ++r) {
            const std::uint32_t key = (*keys[h])[r];
            if (key >= key_count[h]) return plain();
            std::uint32_t& d = dense_[h][key];
            if (d == kNone) {
                d = (std::uint32_t)rep_row_[h].size();
                rep_row_[h].push_back((std::uint32_t)r);
                continue;
            }
            const std::int64_t* a = in.data() + r * C_in + (std::size_t)h * H;
            const std::int64_t* b = in.data() + (std::size_t)rep_row_[h][d] * C_in + (std::size_t)h * H;
            if (std::memcmp(a, b, H * sizeof(std::int64_t)) != 0) return plain();
        }
    }
    MvauCounters local;
    const bool done = path_ == Path::Int8Gemm
                          ? run_halves_with(int8_half_, x_u8_, int8_.x_bias, in, left_key, right_key, rows, out, local)
                          : run_halves_with(int16_half_, x_i16_, 0, in, left_key, right_key, rows, out, local);
    if (!done) return plain();  // a raw outside Input: run() reports it as mvau_layer would
    last_shared_ = rep_row_[0].size() + rep_row_[1].size();
    add_counters(local, counters);
}

}  // namespace hls4pc::kernels
