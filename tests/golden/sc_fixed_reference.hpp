// The executable reference for fixed-point arithmetic: SystemC's sc_fix / sc_ufix, driven
// directly from the spec's definitions (W, I, mode names). It never calls hls4pc code; the
// only shared thing is the plain description of a format below.
#pragma once

#ifndef SC_INCLUDE_FX
#define SC_INCLUDE_FX
#endif
#include <systemc>

#include <cstdint>
#include <string>

namespace golden {

// Mode names as the spec spells them, mapped to SystemC's own enumerators by name.
inline sc_dt::sc_q_mode sc_quant(const std::string& name) {
    if (name == "TRN") return sc_dt::SC_TRN;
    if (name == "TRN_ZERO") return sc_dt::SC_TRN_ZERO;
    if (name == "RND") return sc_dt::SC_RND;
    if (name == "RND_ZERO") return sc_dt::SC_RND_ZERO;
    if (name == "RND_MIN_INF") return sc_dt::SC_RND_MIN_INF;
    if (name == "RND_INF") return sc_dt::SC_RND_INF;
    if (name == "RND_CONV") return sc_dt::SC_RND_CONV;
    throw std::runtime_error("golden: unknown quantization " + name);
}
inline sc_dt::sc_o_mode sc_overflow(const std::string& name) {
    if (name == "WRAP") return sc_dt::SC_WRAP;
    if (name == "SAT") return sc_dt::SC_SAT;
    if (name == "SAT_ZERO") return sc_dt::SC_SAT_ZERO;
    if (name == "SAT_SYM") return sc_dt::SC_SAT_SYM;
    if (name == "WRAP_SM") return sc_dt::SC_WRAP_SM;
    throw std::runtime_error("golden: unknown overflow " + name);
}

inline const char* kQuantNames[] = {"TRN", "TRN_ZERO", "RND", "RND_ZERO", "RND_MIN_INF", "RND_INF", "RND_CONV"};
inline const char* kOverflowNames[] = {"WRAP", "SAT", "SAT_ZERO", "SAT_SYM", "WRAP_SM"};

// The exact value raw * 2^-frac.
inline sc_dt::sc_fxval value_of(std::int64_t raw, int frac) {
    sc_dt::sc_fxval v((sc_dt::int64)raw);
    if (frac > 0) v = v >> frac;
    if (frac < 0) v = v << (-frac);
    return v;
}

// A target register of a runtime format; assign() returns the raw two's complement value.
class Target {
public:
    Target(int w, int i, bool is_signed, const std::string& q, const std::string& o)
        : w_(w), signed_(is_signed),
          s_(is_signed ? w : 1, i, sc_quant(q), sc_overflow(is_signed ? o : "WRAP")),
          u_(is_signed ? 1 : w, i, sc_quant(q), sc_overflow(is_signed ? "WRAP" : o)) {}

    std::int64_t assign(const sc_dt::sc_fxval& v) {
        if (signed_) {
            s_ = v;
            overflowed_ = s_.overflow_flag();
            return sign_extend(s_.range(w_ - 1, 0).to_uint64());
        }
        u_ = v;
        overflowed_ = u_.overflow_flag();
        return (std::int64_t)u_.range(w_ - 1, 0).to_uint64();
    }
    std::int64_t assign(double d) { return assign(sc_dt::sc_fxval(d)); }
    bool overflowed() const { return overflowed_; }

private:
    std::int64_t sign_extend(std::uint64_t bits) const {
        if (w_ < 64 && ((bits >> (w_ - 1)) & 1)) bits |= ~std::uint64_t(0) << w_;
        return (std::int64_t)bits;
    }
    int w_;
    bool signed_;
    sc_dt::sc_fix s_;
    sc_dt::sc_ufix u_;
    bool overflowed_ = false;
};

}  // namespace golden
