// A plain description of a runtime fixed-point format for the golden models (W, I,
// signedness, SystemC mode names), and the sc_fix register of that format. Taken from an
// fx::Format's fields and mode names only; no simulator arithmetic is called.
#pragma once

#include <cstdint>
#include <string>

#include "fixed/format.hpp"
#include "golden/sc_fixed_reference.hpp"

namespace golden {

struct Fmt {
    int w = 8, i = 1;
    bool is_signed = true;
    std::string q = "TRN", o = "WRAP";
    int frac() const { return w - i; }
};

inline std::string strip_ap(std::string_view s) {
    std::string out(s);
    if (out.rfind("AP_", 0) == 0) out = out.substr(3);
    return out;
}

inline Fmt fmt_of(const hls4pc::fx::Format& f) {
    return Fmt{f.width, f.int_bits, f.is_signed, strip_ap(hls4pc::fx::to_string(f.quant)),
               strip_ap(hls4pc::fx::to_string(f.overflow))};
}

inline Target target(const Fmt& f) { return Target(f.w, f.i, f.is_signed, f.q, f.o); }

// The exact value of a raw of format f.
inline sc_dt::sc_fxval val(std::int64_t raw, const Fmt& f) { return value_of(raw, f.frac()); }

// Assigns v to a register of format f, counting an overflow into *count.
inline std::int64_t assign_counted(Target& t, const sc_dt::sc_fxval& v, std::uint64_t& count) {
    const std::int64_t r = t.assign(v);
    if (t.overflowed()) ++count;
    return r;
}

}  // namespace golden
