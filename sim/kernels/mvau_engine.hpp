// A bound MVAU layer for the pipeline's hot loop: the config and weights are validated and
// analysed once, then any number of pixels run through it. Same bits and same overflow
// counters as mvau_layer(cfg, w, in) of the same cfg.variant, always.
//
// When the formats and the actual weights prove that no conversion before Q_Out can round
// or overflow (docs/stages/mvau.md, "Fast path"), the engine computes the accumulators with
// one float (or double) GEMM of the raw integers, which is exact under the bounds checked
// here; Q_Acc(bias) is fx::convert'ed once per channel (and counted per pixel, as the
// reference does), Q_Out per value with fx::convert's rules (WRAP and in-range values by a
// branch-free 32/64-bit copy of them, the rest by fx::convert). Otherwise it runs the
// reference ordered loop of mvau.cpp itself (kernels/mvau_core.hpp).
#pragma once

#include <array>
#include <cstddef>
#include <cstdint>
#include <string>
#include <vector>

#include "kernels/mvau.hpp"
#include "kernels/mvau_int16.hpp"
#include "kernels/mvau_int8.hpp"

namespace hls4pc::kernels {

// Binds a layer's config and weights once (validates both, precomputes), then runs any
// number of pixels. Not thread-safe (owns scratch buffers); one per thread.
class MvauEngine {
public:
    // Which arithmetic run() uses (decided once, in the constructor).
    enum class Path {
        Reference,   // the ordered loop of mvau_layer
        FloatGemm,   // exact float GEMM: every partial sum < 2^24 raw products
        DoubleGemm,  // exact double GEMM: every partial sum < 2^53 raw products
        Int8Gemm,    // exact int8 GEMM (AVX-512 VNNI, when the CPU has it): 8-bit raws,
                     // int32 partial sums provably below 2^31 (kernels/mvau_int8.hpp)
        Int16Gemm,   // exact int16 GEMM (AVX2 vpmaddwd, when the CPU has it): raws that are
                     // int16s, int32 partial sums provably below 2^31 (kernels/mvau_int16.hpp)
    };
    struct Options {
        // false: never the int8 kernel (tests of the float/double selection on any CPU).
        bool int8_kernel = true;
        // false: never the int16 kernel (with int8_kernel false too: the float/double paths).
        bool int16_kernel = true;
    };

    // Throws InputError exactly as mvau_layer would for an invalid cfg or weights.
    MvauEngine(const MvauConfig& cfg, const MvauWeights& w) : MvauEngine(cfg, w, Options{}) {}
    MvauEngine(const MvauConfig& cfg, const MvauWeights& w, const Options& options);

    // in: pixels x in_channels raws of cfg.input (what mvau_layer takes: for Conv the
    // un-replicated pixels, the buffer replication is implied); in must not point into out.
    // out is resized to pixels x out_channels raws of cfg.output. Counters are ADDED to
    // *counters (not reset) when given. A raw outside cfg.input is an InputError with
    // mvau_layer's message (nothing is added to the counters then).
    void run(const std::int64_t* in, std::size_t pixels, Frame& out, MvauCounters* counters = nullptr);
    // Checks the size and raws like mvau_layer (same messages); in may be out.
    void run(const Frame& in, Frame& out, MvauCounters* counters = nullptr);

    // Rows that are [left half | right half] (C_in/2 values each) of which many share a half,
    // as a grouper's [neighbour feature | center feature] rows do: left_key[r] / right_key[r]
    // (< left_keys / right_keys) name row r's halves. The products of each distinct half
    // are summed once, and row r's sums are its two halves' sums added: the same integers
    // (exact integer paths only: every partial sum of a half, or of the two added, is a
    // partial sum of the row, inside the bounds the constructor proved). Rows whose halves
    // differ from the first row of the same key, keys out of range, or a path without
    // halves run as run(in, out) does. Same bits, counters and errors as run(in, out).
    void run_shared_halves(const Frame& in, const std::vector<std::uint32_t>& left_key, std::size_t left_keys,
                           const std::vector<std::uint32_t>& right_key, std::size_t right_keys, Frame& out,
                           MvauCounters* counters = nullptr);
    bool has_halves() const { return halves_; }  // run_shared_halves can share
    // Distinct halves (left + right) the last run_shared_halves summed; 0 when it ran plain.
    std::size_t last_shared_halves() const { return last_shared_; }

    // On: every output raw goes through max(raw, 0) after Q_Out (a ReLU fused after the
    // layer, functional/fused_mvau; Q_Out's overflow count is unchanged). Exact GEMM paths
    // only: returns false (and stays off) on the reference loop.
    bool set_rectify(bool on) {
        rectify_ = on && path_ != Path::Reference;
        return rectify_ == on;
    }

    // The packed input an integer path multiplies (what run_prepacked reads): rows of `stride`
    // elements of `bytes` bytes each, element = raw + offset (1 byte: the int8 kernel's
    // unsigned bytes; 2: the int16 kernel's raws); a padding element may hold anything (its
    // weights are 0). bytes 0: this engine has none (not an integer path).
    struct PackedInput {
        int bytes = 0;
        std::size_t stride = 0;
        std::int64_t offset = 0;
    };
    PackedInput packed_input() const;
    // A narrow hand-off: this engine's outputs go straight into `next`'s packed input (a byte
    // or an int16 a value, not an int64 Frame), and `next` runs them with run_prepacked; the
    // `out` Frames of this engine's runs are not written. nullptr: back to Frames. Refused
    // (false, nothing changes) unless this engine is on an integer path, `next` has a packed
    // input, and every raw of this engine's output format is one of next's input format
    // (holds_exactly(next input, this output): then next's input check cannot fail, and
    // skipping it changes nothing). `next` must outlive this engine's runs.
    bool set_output_into(MvauEngine* next);
    // Outputs are the maximum of each `window` consecutive rows, channel by channel (a
    // max-pool after the layer, functional/fused_mvau; it counts nothing): pixels/window rows.
    // A run of a pixel count not a multiple of window is a std::logic_error (the caller
    // proves it from the graph). 0: every row. Refused (false) off the integer paths or with
    // set_output_into.
    bool set_output_window_max(std::size_t window);
    // Runs on the `pixels` rows the last producer run wrote into this engine's packed input
    // (set_output_into): the same bits and counters as run() on those raws. A pixel count
    // other than the producer's is a std::logic_error (a wiring bug, not bad input).
    void run_prepacked(std::size_t pixels, Frame& out, MvauCounters* counters = nullptr);

    bool fast_path() const { return path_ != Path::Reference; }  // true when the exact GEMM path is used
    Path path() const { return path_; }
    std::string path_reason() const { return reason_; }  // why the fast path is or is not used
    const MvauConfig& config() const { return cfg_; }

private:
    // Checks the fast-path conditions on cfg_ and the weights; on success sets up the GEMM
    // path (path_, matrices, biases) and returns true. Sets reason_ either way.
    bool plan_fast_path(const MvauWeights& w);
    template <class T>
    void run_gemm(const std::int64_t* in, std::size_t pixels, std::int64_t* out, std::vector<T>& x,
                  std::vector<T>& y, const std::vector<T>& wt, MvauCounters& cnt);
    // Q_Out of the exact sums y (pixels x C_out: rows row0.. of the output) into out's rows
    // (out: the whole output; or into into_'s packed input), with the output counters.
    template <class T>
    void finish_outputs(const T* y, std::size_t row0, std::size_t pixels, std::int64_t* out, MvauCounters& cnt);
    std::size_t chunk_rows() const;  // rows an integer kernel sums before they are converted
    // An integer kernel k (Int8Gemm, Int16Gemm): the inputs plus `offset` into x as T (unless
    // in is nullptr: x holds them already), the int32 sums into y_i32_, then Q_Out.
    template <class T, class Kernel>
    void run_integer(const Kernel& k, std::vector<T>& x, std::int64_t offset, const std::int64_t* in,
                     std::size_t pixels, std::int64_t* out, MvauCounters& cnt);
    // A run's counters added to the caller's (when given).
    static void add_counters(const MvauCounters& run, MvauCounters* total);
    // The packed input sized for `pixels` rows (a producer then writes them), and its data.
    void* packed_rows(std::size_t pixels);
    void* packed_data();
    // out sized for `pixels` outputs and its data, or nullptr (out untouched) when into_ takes them.
    std::int64_t* output_rows(Frame& out, std::size_t pixels);
    // The halves' packed inputs: rows `reps` (row indices of in), columns [c0, c0 + C_in/2).
    template <class T>
    bool pack_half(const std::int64_t* in, const std::vector<std::uint32_t>& reps, std::size_t c0,
                   std::size_t stride, std::int64_t offset, std::vector<T>& x) const;
    template <class T, class Kernel>
    bool run_halves_with(const std::array<Kernel, 2>& k, std::vector<T>& x, std::int64_t offset, const Frame& in,
                         const std::vector<std::uint32_t>& left_key, const std::vector<std::uint32_t>& right_key,
                         std::size_t rows, Frame& out, MvauCounters& cnt);
    void check_input(const std::int64_t* in, std::size_t n) const;
    [[noreturn]] void throw_bad_raw(const std::int64_t* in, std::size_t i) const;

    MvauConfig cfg_;
    Options options_;
    Path path_ = Path::Reference;
    std::string reason_;
    MvauWeights ref_weights_;  // the memories, kept for the reference path only

    // GEMM path: the weight matrix as C_in x C_out column-major (element (c, o) at
    // o*C_in + c, i.e. the C_out x C_in matrix row-major), Q_Acc(bias) per output channel,
    // how many of those conversions overflow (counted once per pixel, as the reference
    // does), and the shift from product to accumulator fractional bits.
    std::vector<float> wt_float_;
    std::vector<double> wt_double_;
    std::vector<std::int64_t> bias_acc_;
    std::uint64_t bias_overflows_per_pixel_ = 0;
    int acc_shift_ = 0;

    // Scratch, sized for one pixel by the constructor, grown on demand, reused across calls.
    std::vector<float> x_float_, y_float_;
    std::vector<double> x_double_, y_double_;
    Frame in_copy_;
    // Int8 path: the packed weights, and the inputs as bytes / the int32 sums (scratch).
    detail::Int8Gemm int8_;
    std::vector<std::uint8_t> x_u8_;
    std::vector<std::int32_t> y_i32_;
    // Int16 path: the packed weights and the inputs as int16s (scratch; the sums in y_i32_).
    detail::Int16Gemm int16_;
    std::vector<std::int16_t> x_i16_;
    // Shared halves (even C_in, integer paths): the weights' left and right column halves
    // packed for the same kernel, the halves' sums, and the distinct halves' rows.
    bool rectify_ = false;
    MvauEngine* into_ = nullptr;        // set_output_into
    std::size_t window_ = 0;            // set_output_window_max
    std::vector<std::int64_t> window_rows_;  // a chunk's converted rows, before their maximum
    std::size_t prepacked_pixels_ = 0;  // rows a producer wrote into the packed input
    bool halves_ = false;
    std::size_t last_shared_ = 0;
    std::array<detail::Int8Gemm, 2> int8_half_;
    std::array<detail::Int16Gemm, 2> int16_half_;
    std::array<std::vector<std::int32_t>, 2> y_half_;
    std::array<std::vector<std::uint32_t>, 2> rep_row_, dense_;
};

}  // namespace hls4pc::kernels
