// Every raw of every source format up to 10 bits, converted into every target format with
// W <= 8, I in [-2, W+2], signed and unsigned, under all quantization x overflow pairs,
// against SystemC's sc_fix/sc_ufix. Identical bits and identical overflow flags.
#include <catch2/catch.hpp>

#include <vector>

#include "fixed/quantize.hpp"
#include "golden/sc_fixed_reference.hpp"

using namespace hls4pc;

namespace {

struct Source {
    std::int64_t raw;
    int frac;
    sc_dt::sc_fxval value;
};

// All raws of signed and unsigned sources of width `w`, at every binary-point position with
// integer bits -2..w+2, so the fractional bits dropped or added cover both signs.
std::vector<Source> sources_of_width(int w) {
    std::vector<Source> out;
    for (int int_bits = -2; int_bits <= w + 2; ++int_bits) {
        const int frac = w - int_bits;
        for (std::int64_t raw = -(std::int64_t(1) << (w - 1)); raw < (std::int64_t(1) << w); ++raw)
            out.push_back({raw, frac, golden::value_of(raw, frac)});  // signed and unsigned ranges
    }
    return out;
}

std::uint64_t compare_all_targets(int src_width) {
    const std::vector<Source> sources = sources_of_width(src_width);
    std::uint64_t cases = 0, mismatches = 0;
    for (int w = 1; w <= 8; ++w)
        for (int i = -2; i <= w + 2; ++i)
            for (bool is_signed : {true, false})
                for (int qi = 0; qi < 7; ++qi)
                    for (int oi = 0; oi < 5; ++oi) {
                        if (!is_signed && fx::kAllOverflow[oi] == fx::Overflow::WRAP_SM) continue;
                        const fx::Format dst =
                            fx::Format::make(w, i, is_signed, fx::kAllQuant[qi], fx::kAllOverflow[oi]);
                        golden::Target ref(w, i, is_signed, golden::kQuantNames[qi], golden::kOverflowNames[oi]);
                        for (const Source& s : sources) {
                            std::uint64_t ovf = 0;
                            const std::int64_t got = fx::convert((fx::wide_t)s.raw, s.frac, dst, &ovf);
                            const std::int64_t want = ref.assign(s.value);
                            ++cases;
                            if (got != want || (ovf != 0) != ref.overflowed()) {
                                if (++mismatches <= 5)
                                    UNSCOPED_INFO("raw " << s.raw << " frac " << s.frac << " -> " << dst.str()
                                                         << ": got " << got << " ovf " << ovf << ", sc_fix "
                                                         << want << " ovf " << ref.overflowed());
                            }
                        }
                    }
    CHECK(mismatches == 0);
    return cases;
}

}  // namespace

#define EXHAUSTIVE_WIDTH(W)                                                                        \
    TEST_CASE("quantize: exhaustive from width " #W " sources against sc_fix", "[fixed][golden]") { \
        const std::uint64_t cases = compare_all_targets(W);                                        \
        WARN("compared " << cases << " conversions with sc_fix");                                  \
        CHECK(cases > 0);                                                                          \
    }

EXHAUSTIVE_WIDTH(1)
EXHAUSTIVE_WIDTH(2)
EXHAUSTIVE_WIDTH(3)
EXHAUSTIVE_WIDTH(4)
EXHAUSTIVE_WIDTH(5)
EXHAUSTIVE_WIDTH(6)
EXHAUSTIVE_WIDTH(7)
EXHAUSTIVE_WIDTH(8)
EXHAUSTIVE_WIDTH(9)
EXHAUSTIVE_WIDTH(10)
