// 10^6 random conversions, products and sums for widths up to 32 and up to 64 bits, and
// random doubles, against SystemC's sc_fix/sc_ufix. Identical bits, identical overflow flags.
#include <catch2/catch.hpp>

#include <algorithm>
#include <random>

#include "fixed/quantize.hpp"
#include "golden/sc_fixed_reference.hpp"

using namespace hls4pc;

namespace {

struct RandomFormat {
    fx::Format fmt;
    int qi, oi;
};

RandomFormat random_format(std::mt19937_64& rng, int max_width) {
    const bool is_signed = rng() & 1;
    const int w = 1 + (int)(rng() % (std::uint64_t)(is_signed ? max_width : std::min(max_width, 63)));
    const int i = -w / 2 + (int)(rng() % (std::uint64_t)(2 * w + 1));  // I in [-w/2, 3w/2]
    const int qi = (int)(rng() % 7);
    int oi = (int)(rng() % 5);
    if (!is_signed && oi == 4) oi = 0;
    return {fx::Format::make(w, i, is_signed, fx::kAllQuant[qi], fx::kAllOverflow[oi]), qi, oi};
}

std::int64_t random_raw(std::mt19937_64& rng, const fx::Format& f) {
    // Mostly uniform over the range, sometimes the extremes (where wrap and saturation live).
    switch (rng() % 8) {
        case 0: return f.min_raw();
        case 1: return f.max_raw();
        default: {
            const std::uint64_t span = (std::uint64_t)f.max_raw() - (std::uint64_t)f.min_raw();
            const std::uint64_t off = span == ~std::uint64_t(0) ? rng() : rng() % (span + 1);
            return (std::int64_t)((std::uint64_t)f.min_raw() + off);
        }
    }
}

golden::Target target_of(const RandomFormat& r) {
    return golden::Target(r.fmt.width, r.fmt.int_bits, r.fmt.is_signed, golden::kQuantNames[r.qi],
                          golden::kOverflowNames[r.oi]);
}

sc_dt::sc_fxval fxval_of(std::int64_t raw, const fx::Format& f) { return golden::value_of(raw, f.frac_bits()); }

void random_cases(int max_width, std::uint64_t seed, int n) {
    std::mt19937_64 rng(seed);
    int bad_convert = 0, bad_mul = 0, bad_add = 0;
    for (int k = 0; k < n; ++k) {
        const RandomFormat a = random_format(rng, max_width), d = random_format(rng, max_width);
        RandomFormat b = random_format(rng, max_width);
        // fx::add keeps sums in 127 bits: binary points at most 60 bits apart (beyond, it throws).
        const int frac_b = std::clamp(b.fmt.frac_bits(), a.fmt.frac_bits() - 60, a.fmt.frac_bits() + 60);
        b.fmt = fx::Format::make(b.fmt.width, b.fmt.width - frac_b, b.fmt.is_signed, b.fmt.quant, b.fmt.overflow);
        const std::int64_t ra = random_raw(rng, a.fmt), rb = random_raw(rng, b.fmt);
        golden::Target ref = target_of(d);
        const sc_dt::sc_fxval va = fxval_of(ra, a.fmt), vb = fxval_of(rb, b.fmt);
        std::uint64_t ovf = 0;

        const std::int64_t c = fx::convert(ra, a.fmt, d.fmt, &ovf);
        if (c != ref.assign(va) || (ovf != 0) != ref.overflowed()) {
            if (++bad_convert <= 3) UNSCOPED_INFO("convert " << ra << " " << a.fmt.str() << " -> " << d.fmt.str());
        }
        ovf = 0;
        const std::int64_t p = fx::convert(fx::mul(ra, a.fmt, rb, b.fmt), d.fmt, &ovf);
        if (p != ref.assign(va * vb) || (ovf != 0) != ref.overflowed()) {
            if (++bad_mul <= 3)
                UNSCOPED_INFO("mul " << ra << " " << a.fmt.str() << " * " << rb << " " << b.fmt.str() << " -> "
                                     << d.fmt.str());
        }
        ovf = 0;
        const std::int64_t s = fx::convert(fx::add(fx::exact(ra, a.fmt), fx::exact(rb, b.fmt)), d.fmt, &ovf);
        if (s != ref.assign(va + vb) || (ovf != 0) != ref.overflowed()) {
            if (++bad_add <= 3)
                UNSCOPED_INFO("add " << ra << " " << a.fmt.str() << " + " << rb << " " << b.fmt.str() << " -> "
                                     << d.fmt.str());
        }
    }
    CHECK(bad_convert == 0);
    CHECK(bad_mul == 0);
    CHECK(bad_add == 0);
    WARN("compared " << 3 * n << " random conversions/products/sums (max width " << max_width << ")");
}

}  // namespace

TEST_CASE("quantize: 10^6 random cases up to 32 bits against sc_fix", "[fixed][golden]") {
    random_cases(32, 0x5eed32, 1000000);
}

TEST_CASE("quantize: 10^6 random cases up to 64 bits against sc_fix", "[fixed][golden]") {
    random_cases(64, 0x5eed64, 1000000);
}

TEST_CASE("quantize: random doubles against sc_fix", "[fixed][golden]") {
    std::mt19937_64 rng(77);
    std::uniform_real_distribution<double> mant(-1.0, 1.0);
    int bad = 0;
    const int n = 200000;
    for (int k = 0; k < n; ++k) {
        const RandomFormat d = random_format(rng, 64);
        const double v = std::ldexp(mant(rng), (int)(rng() % 160) - 80);
        golden::Target ref = target_of(d);
        std::uint64_t ovf = 0;
        const std::int64_t got = fx::from_double(v, d.fmt, &ovf);
        if (got != ref.assign(v) || (ovf != 0) != ref.overflowed()) {
            if (++bad <= 3) UNSCOPED_INFO("double " << v << " -> " << d.fmt.str());
        }
    }
    CHECK(bad == 0);
}

TEST_CASE("quantize: non-finite doubles are rejected", "[fixed]") {
    const fx::Format f = fx::Format::parse("ap_fixed<8,1>");
    CHECK_THROWS_WITH(fx::from_double(std::nan(""), f, nullptr, "data.h5:/data[3]"),
                      Catch::Contains("data.h5:/data[3]") && Catch::Contains("non-finite"));
    CHECK_THROWS_AS(fx::from_double(HUGE_VAL, f), InputError);
}

TEST_CASE("quantize: sums too wide for 127 bits are refused, not wrong", "[fixed]") {
    const fx::Format fine = fx::Format::make(64, -40, true), coarse = fx::Format::make(64, 64, true);
    CHECK_THROWS_AS(fx::add(fx::exact(INT64_MAX, fine), fx::exact(INT64_MAX, coarse)), InputError);
    CHECK_NOTHROW(fx::add(fx::exact(INT64_MAX, fine), fx::exact(0, coarse)));
}
