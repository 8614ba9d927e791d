#include "fixed/library_modes.hpp"

#include <cmath>

#include "util/error.hpp"

namespace hls4pc::fx {

namespace {
// Bits of magnitude above the binary point: values lie in [-2^m, 2^m) (signed) or [0, 2^m).
int magnitude_bits(const Format& f) { return f.is_signed ? f.int_bits - 1 : f.int_bits; }
}  // namespace

bool conversion_rounds(const Format& from, const Format& to) { return to.frac_bits() < from.frac_bits(); }

bool conversion_overflows(const Format& from, const Format& to) {
    if (from.is_signed && !to.is_signed) return true;  // negative values
    const int mf = magnitude_bits(from), mt = magnitude_bits(to);
    if (mt < mf) return true;
    // Equal magnitude bits: from's largest value may round up to 2^m, one past to's maximum
    // (TRN and TRN_ZERO never round a value away from zero past it).
    const bool rounds_up = conversion_rounds(from, to) && to.quant != Quant::TRN && to.quant != Quant::TRN_ZERO;
    if (mt == mf && rounds_up) return true;
    // SAT_SYM keeps signed values in [-max, max]: from's lowest -2^mf is out when it is
    // below -(2^mt - ulp), i.e. mt == mf or to's ulp 2^(mt - W + 1) above 2^mf.
    if (to.overflow == Overflow::SAT_SYM && to.is_signed && from.is_signed && (mt <= mf || mt - (to.width - 1) > mf))
        return true;
    return false;
}

bool accumulation_overflows(const Format& term, std::uint64_t terms, const Format& bias, const Format& acc) {
    if (!acc.is_signed && (term.is_signed || bias.is_signed)) return true;
    // Everything relative to 2^ma, acc's magnitude: |partial sum| <= terms x 2^mt + 2^mb, and
    // a rounding conversion adds at most one acc ulp each (terms + 1 of them).
    const int ma = magnitude_bits(acc);
    const double ulp = std::ldexp(1.0, -acc.frac_bits() - ma);
    const bool rounds = conversion_rounds(term, acc) || conversion_rounds(bias, acc);
    const double bound = (double)terms * std::ldexp(1.0, magnitude_bits(term) - ma) +
                         std::ldexp(1.0, magnitude_bits(bias) - ma) + (rounds ? ((double)terms + 1) * ulp : 0.0);
    // acc's largest value is 2^ma - ulp (SAT_SYM's lowest is minus that: the same bound);
    // the margin keeps a double's rounding on the cautious side.
    return bound * (1 + 1e-12) > 1.0 - ulp;
}

bool library_modes_suffice(const Format& to, bool rounds, bool overflows) {
    return (!rounds || to.quant == Quant::RND_ZERO) && (!overflows || to.overflow == Overflow::WRAP);
}

std::string library_modes_lacking(const Format& to, bool rounds, bool overflows) {
    std::string s;
    if (rounds && to.quant != Quant::RND_ZERO)
        s = "quantization " + std::string(to_string(to.quant)) + " where the conversion rounds (the library's: AP_RND_ZERO)";
    if (overflows && to.overflow != Overflow::WRAP)
        s += (s.empty() ? "" : ", ") + std::string("overflow ") + std::string(to_string(to.overflow)) +
             " where it overflows (the library's: AP_WRAP)";
    return s;
}

Format library_storage_format(const Format& f) {
    if (f.int_bits >= 0) return f;
    const int width = f.width - f.int_bits;
    if (width > 64)
        throw InputError("format " + f.str() + ": its library storage ap_fixed<" + std::to_string(width) +
                         ",0> (negative integer bits widened) is wider than 64 bits, expected at most 64");
    Format g = Format::make(width, 0, f.is_signed, f.quant, f.overflow);
    g.spelled_modes = f.spelled_modes;
    return g;
}

}  // namespace hls4pc::fx
