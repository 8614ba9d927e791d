// The library-mode predicates (fixed/library_modes.hpp) the builder's requant insertion and
// check::library_compatibility share, checked exhaustively on small formats through
// fx::convert (itself pinned to SystemC in quantize_exhaustive_test): where they say a
// conversion cannot round or overflow, none does; where they say the library's
// RND_ZERO/WRAP suffices, it gives the very bits of the format's own modes.
#include <catch2/catch.hpp>

#include <vector>

#include "fixed/library_modes.hpp"
#include "fixed/quantize.hpp"

using namespace hls4pc;
using fx::Format;

namespace {

std::vector<Format> shapes() {  // W 1..5, I -2..6, signed and unsigned, TRN/WRAP
    std::vector<Format> v;
    for (int w = 1; w <= 5; ++w)
        for (int i = -2; i <= 6; ++i)
            for (bool s : {true, false}) v.push_back(Format::make(w, i, s));
    return v;
}

}  // namespace

TEST_CASE("library modes: the predicates are sound on every small format pair and mode", "[fixed][library]") {
    const auto all = shapes();
    std::uint64_t pairs = 0, unsound = 0, library_differs = 0, suffices = 0;
    for (const Format& from : all)
        for (const Format& shape : all)
            for (fx::Quant q : fx::kAllQuant)
                for (fx::Overflow o : fx::kAllOverflow) {
                    if (!shape.is_signed && o == fx::Overflow::WRAP_SM) continue;
                    const Format to = Format::make(shape.width, shape.int_bits, shape.is_signed, q, o);
                    const Format lib = Format::make(shape.width, shape.int_bits, shape.is_signed, fx::Quant::RND_ZERO,
                                                    fx::Overflow::WRAP);
                    const bool rounds = fx::conversion_rounds(from, to), overflows = fx::conversion_overflows(from, to);
                    const bool same = fx::library_modes_suffice(to, rounds, overflows);
                    CHECK(same == fx::library_modes_lacking(to, rounds, overflows).empty());
                    suffices += same;
                    ++pairs;
                    for (std::int64_t x = from.min_raw(); x <= from.max_raw(); ++x) {
                        std::uint64_t ovf = 0;
                        const std::int64_t y = fx::convert(x, from, to, &ovf);
                        if (!overflows && ovf) ++unsound;
                        if (!rounds && !overflows && y != x * (std::int64_t(1) << (to.frac_bits() - from.frac_bits())))
                            ++unsound;
                        if (same && y != fx::convert(x, from, lib)) ++library_differs;
                    }
                }
    INFO(pairs << " pairs");
    CHECK(unsound == 0);
    CHECK(library_differs == 0);
    CHECK(suffices > 0);
    CHECK(suffices < pairs);
}

TEST_CASE("library modes: where a conversion rounds or overflows", "[fixed][library]") {
    const Format acc = Format::parse("ap_fixed<32,20,AP_RND_CONV,AP_SAT>");
    const Format out = Format::parse("ap_fixed<8,5,AP_RND_CONV,AP_SAT>");
    CHECK(fx::conversion_rounds(acc, out));
    CHECK(fx::conversion_overflows(acc, out));
    CHECK_FALSE(fx::library_modes_suffice(out, true, true));
    CHECK(fx::library_modes_lacking(out, true, true) ==
          "quantization AP_RND_CONV where the conversion rounds (the library's: AP_RND_ZERO), overflow AP_SAT where it "
          "overflows (the library's: AP_WRAP)");
    // Into a format holding every value exactly: neither, and any modes do.
    const Format wide = Format::parse("ap_fixed<40,28,AP_RND_CONV,AP_SAT>");
    CHECK_FALSE(fx::conversion_rounds(acc, wide));
    CHECK_FALSE(fx::conversion_overflows(acc, wide));
    CHECK(fx::library_modes_suffice(wide, false, false));
    // Signed into unsigned always may overflow (negative values); SAT_SYM's lowest raw.
    CHECK(fx::conversion_overflows(Format::parse("ap_fixed<8,3>"), Format::parse("ap_ufixed<16,8>")));
    CHECK(fx::conversion_overflows(Format::parse("ap_fixed<8,3>"), Format::parse("ap_fixed<8,3,AP_TRN,AP_SAT_SYM>")));
    CHECK_FALSE(fx::conversion_overflows(Format::parse("ap_fixed<8,3>"), Format::parse("ap_fixed<8,3,AP_TRN,AP_SAT>")));
}

TEST_CASE("library modes: the accumulation bound", "[fixed][library]") {
    // The trained layers: 16-bit products of ap_fixed<16,4> (|x| <= 8), 512 of them, an 8-bit
    // bias of ap_fixed<8,3>: |sum| <= 512 x 8 + 4 = 4100 < 2^19, ap_fixed<32,20> holds it.
    const Format mul = Format::parse("ap_fixed<16,4>"), bias = Format::parse("ap_fixed<8,3>");
    CHECK_FALSE(fx::accumulation_overflows(mul, 512, bias, Format::parse("ap_fixed<32,20,AP_RND_CONV,AP_SAT>")));
    // ap_fixed<24,13> holds [-4096, 4096): 4100 does not fit; 511 products + bias (4092) do.
    CHECK(fx::accumulation_overflows(mul, 512, bias, Format::parse("ap_fixed<24,13>")));
    CHECK_FALSE(fx::accumulation_overflows(mul, 511, bias, Format::parse("ap_fixed<24,13>")));
    // An unsigned accumulator of signed terms; fewer fraction bits (a rounding per add).
    CHECK(fx::accumulation_overflows(mul, 1, bias, Format::parse("ap_ufixed<32,20>")));
    CHECK_FALSE(fx::accumulation_overflows(mul, 512, bias, Format::parse("ap_fixed<24,20>")));
}

TEST_CASE("library modes: negative integer bits are stored as the equal-valued ap_fixed<W-I,0>", "[fixed][library]") {
    const Format w = Format::parse("ap_fixed<8,-1,AP_RND_CONV,AP_SAT>");
    const Format g = fx::library_storage_format(w);
    CHECK(g.width == 9);
    CHECK(g.int_bits == 0);
    CHECK(g.frac_bits() == w.frac_bits());
    CHECK(g.is_signed);
    for (std::int64_t x = w.min_raw(); x <= w.max_raw(); ++x) CHECK(g.contains(x));
    CHECK(fx::library_storage_format(Format::parse("ap_ufixed<6,-3>")).str() == "ap_ufixed<9,0>");
    CHECK(fx::library_storage_format(Format::parse("ap_fixed<8,1>")) == Format::parse("ap_fixed<8,1>"));
    CHECK_THROWS_WITH(fx::library_storage_format(Format::make(60, -10, true)),
                      Catch::Contains("ap_fixed<60,-10>") && Catch::Contains("70,0") && Catch::Contains("at most 64"));
}
