// Resources arithmetic and the memory primitives: RAMB18 tiling (bram18_for), distributed
// RAM, the ram_style rule, multipliers in LUTs or DSP tiles.
#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "resources/resources.hpp"

namespace hls4pc::resources {

Resources& Resources::operator+=(const Resources& o) {
    for (auto f : kFields) this->*f += o.*f;
    return *this;
}

Resources operator+(Resources a, const Resources& b) { return a += b; }

Resources operator*(double k, Resources r) {
    for (auto f : Resources::kFields) r.*f *= k;
    return r;
}

namespace {
std::uint64_t ceil_div(std::uint64_t a, std::uint64_t b) { return (a + b - 1) / b; }

// RAMB18 in simple dual-port mode: {width, depth} (UG473 "Block RAM Port Aspect Ratios").
// 9/18/36 widths include the parity bits, which HLS memories use as data.
struct Aspect {
    std::uint64_t width, depth;
};
constexpr Aspect kRamb18Aspects[] = {{1, 16384}, {2, 8192}, {4, 4096}, {9, 2048}, {18, 1024}, {36, 512}};
}  // namespace

std::uint64_t bram18_for(std::uint64_t width_bits, std::uint64_t depth) {
    if (width_bits == 0 || depth == 0) return 0;
    std::uint64_t best = UINT64_MAX;
    for (const auto& a : kRamb18Aspects) best = std::min(best, ceil_div(width_bits, a.width) * ceil_div(depth, a.depth));
    return best;
}

double lutram_luts(const MemoryCoeffs& m, std::uint64_t width_bits, std::uint64_t depth) {
    if (width_bits == 0 || depth == 0) return 0;
    const double columns = std::ceil((double)depth / m.lutram_depth);
    return m.lutram_luts_per_bit * (double)width_bits * columns;
}

Resources memory_resources(const MemoryCoeffs& m, const std::string& ram_style, std::uint64_t width_bits,
                           std::uint64_t depth, std::uint64_t banks, std::string* note) {
    Resources r;
    if (width_bits == 0 || depth == 0 || banks == 0) {
        if (note) *note = "empty";
        return r;
    }
    bool lutram = false;
    std::string why;
    if (ram_style == "distributed") {
        lutram = true;
        why = "ram_style distributed";
    } else if (ram_style == "block") {
        why = "ram_style block";
    } else if (ram_style == "auto") {
        lutram = (double)depth <= m.auto_lutram_max_depth;
        why = "auto: depth " + std::to_string(depth) + (lutram ? " <= " : " > ") +
              std::to_string((long long)m.auto_lutram_max_depth);
    } else {
        throw std::logic_error("memory_resources: ram_style '" + ram_style + "'");
    }
    const std::string shape = (banks > 1 ? std::to_string(banks) + " banks of " : std::string()) +
                              std::to_string(width_bits) + " b x " + std::to_string(depth);
    if (lutram) {
        const double luts = (double)banks * lutram_luts(m, width_bits, depth);
        r.lut = luts;
        r.lutram = luts;
        if (note) *note = shape + " in LUTRAM (" + why + "): " + std::to_string((long long)std::llround(luts)) + " LUT";
    } else {
        r.bram18 = (double)(banks * bram18_for(width_bits, depth));
        if (note) *note = shape + " in BRAM (" + why + "): " + std::to_string((long long)r.bram18) + " BRAM18";
    }
    return r;
}

double mux_luts(const MemoryCoeffs& m, std::uint64_t inputs) {
    return inputs <= 1 ? 0.0 : m.mux_lut_per_input * (double)inputs;
}

Resources register_array_resources(const MemoryCoeffs& m, std::uint64_t width_bits, std::uint64_t entries,
                                   std::uint64_t read_sites, std::uint64_t write_sites, std::string* note) {
    Resources r;
    if (width_bits == 0 || entries == 0) {
        if (note) *note = "empty";
        return r;
    }
    const double w = (double)width_bits, n = (double)entries;
    r.ff = n * w;
    const double reads = (double)read_sites * w * mux_luts(m, entries);
    // A register written from one site needs no data mux (its enable holds the value).
    const double write_mux = n * w * mux_luts(m, write_sites);
    const double decode_luts_a_site = std::ceil((double)ceil_log2(entries) / m.decode_bits_per_lut);
    const double decoders = n * (double)write_sites * decode_luts_a_site;
    r.lut = reads + write_mux + decoders;
    if (note) {
        auto i = [](double v) { return std::to_string((long long)std::llround(v)); };
        *note = i(n) + " x " + i(w) + " b as registers (partitioned complete, indexed by a variable): " + i(r.ff) +
                " FF; " + std::to_string(read_sites) + " read muxes " + i(n) + ":1 (" + i(reads) + " LUT), " +
                std::to_string(write_sites) + " write sites (data muxes " + i(write_mux) + " LUT, enable decoders " +
                i(decoders) + " LUT)";
    }
    return r;
}

double multiplier_luts(const MultiplierCoeffs& c, int a_bits, int b_bits) {
    const double s = (double)a_bits + (double)b_bits;
    const double v = c.k_ceil * s * std::ceil(s / c.ceil_bits) + c.k_sum * s + c.k_prod * (double)a_bits * b_bits +
                     c.k_const;
    return std::max(0.0, v);
}

double multiplier_dsps(const MultiplierCoeffs& c, int a_bits, int b_bits) {
    const double a = a_bits, b = b_bits;
    const double one = std::ceil(a / c.dsp_a_bits) * std::ceil(b / c.dsp_b_bits);
    const double other = std::ceil(b / c.dsp_a_bits) * std::ceil(a / c.dsp_b_bits);
    return std::min(one, other);
}

long long whole_count(double v, bool bram) {
    if (!std::isfinite(v)) return 0;
    return bram ? (long long)std::ceil(v - 1e-9) : std::llround(v);
}

std::string count_text(double v, bool bram) {
    std::string d = std::to_string(whole_count(v, bram));
    const bool neg = !d.empty() && d[0] == '-';
    for (int i = (int)d.size() - 3; i > (neg ? 1 : 0); i -= 3) d.insert((std::size_t)i, ",");
    return d;
}

int ceil_log2(std::uint64_t x) {
    int b = 0;
    while (b < 64 && (std::uint64_t(1) << b) < x) ++b;
    return b;
}

}  // namespace hls4pc::resources
