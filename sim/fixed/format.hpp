// A fixed-point format as Vivado HLS spells it: ap_fixed<W,I,Q,O>, ap_ufixed<W,I,Q,O>,
// ap_int<W>, ap_uint<W>. Values are held as raw two's complement integers in int64_t
// (value = raw * 2^-F, F = W - I); the arithmetic lives in quantize.hpp.
//
// Limits (checked by Format::make / parse): 1 <= W <= 64 for signed formats and
// 1 <= W <= 63 for unsigned ones (the raw must fit an int64_t), and |I| <= 1024.
#pragma once

#include <cstdint>
#include <string>
#include <string_view>

namespace hls4pc::fx {

// Quantization modes (spec section 1); the enumerator order is fixed because
// hardware configs and reports print the names, never the numbers.
enum class Quant : std::uint8_t { TRN, TRN_ZERO, RND, RND_ZERO, RND_MIN_INF, RND_INF, RND_CONV };
// Overflow modes (spec section 1).
enum class Overflow : std::uint8_t { WRAP, SAT, SAT_ZERO, SAT_SYM, WRAP_SM };

inline constexpr Quant kAllQuant[] = {Quant::TRN,     Quant::TRN_ZERO,    Quant::RND,
                                      Quant::RND_ZERO, Quant::RND_MIN_INF, Quant::RND_INF,
                                      Quant::RND_CONV};
inline constexpr Overflow kAllOverflow[] = {Overflow::WRAP, Overflow::SAT, Overflow::SAT_ZERO,
                                            Overflow::SAT_SYM, Overflow::WRAP_SM};

// "AP_TRN", "AP_RND_ZERO", ... (the HLS spelling).
std::string_view to_string(Quant q);
std::string_view to_string(Overflow o);
// Accepts the HLS spelling with or without the "AP_" prefix; throws InputError otherwise.
Quant parse_quant(std::string_view text);
Overflow parse_overflow(std::string_view text);

struct Format {
    int width = 8;             // W: total bits
    int int_bits = 1;          // I: integer bits, sign included when signed; may be <0 or >W
    bool is_signed = true;
    Quant quant = Quant::TRN;  // HLS defaults: AP_TRN, AP_WRAP
    Overflow overflow = Overflow::WRAP;
    bool is_integer_type = false;  // spelled ap_int/ap_uint (printing only; I == W)
    int spelled_modes = 0;         // how many modes the text named (printing only)

    int frac_bits() const { return width - int_bits; }
    std::int64_t max_raw() const {
        return is_signed ? (std::int64_t)((std::uint64_t(1) << (width - 1)) - 1)
                         : (std::int64_t)((std::uint64_t(1) << width) - 1);
    }
    std::int64_t min_raw() const {
        return is_signed ? -(std::int64_t)((std::uint64_t(1) << (width - 1)) - 1) - 1 : 0;
    }
    bool contains(std::int64_t raw) const { return raw >= min_raw() && raw <= max_raw(); }

    double to_double(std::int64_t raw) const;
    // The HLS spelling: ap_fixed<8,1,AP_RND_ZERO,AP_WRAP>; modes are omitted where they are
    // the defaults (and a trailing default overflow is omitted), ap_int/ap_uint stay so.
    std::string str() const;

    // Checked constructor: throws InputError naming the offending value.
    static Format make(int width, int int_bits, bool is_signed, Quant q = Quant::TRN,
                       Overflow o = Overflow::WRAP);
    static Format parse(std::string_view text);

    // Equality of arithmetic meaning (spelling ignored).
    bool operator==(const Format& other) const {
        return width == other.width && int_bits == other.int_bits &&
               is_signed == other.is_signed && quant == other.quant &&
               overflow == other.overflow;
    }
    bool operator!=(const Format& other) const { return !(*this == other); }
};

}  // namespace hls4pc::fx
