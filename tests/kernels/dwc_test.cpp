// Data-width converter: validation, word counts, identity on flat frames, and the packed-word
// regrouping against a bit-level reference (concatenate every input word's bits, cut into
// output words).
#include <catch2/catch.hpp>

#include <random>
#include <vector>

#include "kernels/arith_random.hpp"
#include "kernels/dwc.hpp"

using namespace hls4pc;
using namespace hls4pc::kernels;
using arith_test::uniform;

namespace {

// All bits of a stream, word 0 first, least significant bit first within a word.
std::vector<bool> bits_of(const fx::PackedStream& s) {
    std::vector<bool> bits;
    for (std::size_t w = 0; w < s.size(); ++w)
        for (int b = 0; b < s.word_bits(); ++b) bits.push_back((s.word(w)[b / 64] >> (b % 64)) & 1);
    return bits;
}

}  // namespace

TEST_CASE("dwc: validate and word counts, lanes that do not divide each other", "[kernels][dwc]") {
    DwcConfig c;
    c.channels = 12;
    c.in_lanes = 4;
    c.out_lanes = 6;
    CHECK_NOTHROW(c.validate());
    CHECK(c.words_in_per_pixel() == 3);
    CHECK(c.words_out_per_pixel() == 2);
    CHECK(c.lcm_lanes() == 12);
    CHECK(c.in_word_bits() == 32);
    CHECK(c.out_word_bits() == 48);
    CHECK(dwc_words_in(c, 5) == 15);
    CHECK(dwc_words_out(c, 5) == 10);
    c.channels = 10;
    CHECK_THROWS_WITH(c.validate("dwc3"), Catch::Contains("dwc3") && Catch::Contains("in_lanes 4 does not divide NumChannels 10"));
    c.in_lanes = 5;
    CHECK_THROWS_WITH(c.validate(), Catch::Contains("out_lanes 6 does not divide NumChannels 10"));
}

TEST_CASE("dwc: identity on flat frames, checks shape and raws", "[kernels][dwc]") {
    DwcConfig c;
    c.channels = 4;
    c.in_lanes = 2;
    c.out_lanes = 4;
    const Frame f = {1, -2, 3, -4, 5, 6, 7, 8};
    CHECK(dwc(c, f) == f);
    CHECK_THROWS_AS(dwc(c, Frame(6, 0)), InputError);
    CHECK_THROWS_WITH(dwc(c, {1, 2, 3, 400}), Catch::Contains("dwc input[3]"));
}

TEST_CASE("dwc: packed words regrouped, 4 -> 6 lanes hand case", "[kernels][dwc]") {
    DwcConfig c;
    c.channels = 12;
    c.in_lanes = 4;
    c.out_lanes = 6;
    c.format = fx::Format::make(4, 4, true);
    Frame vals;
    for (int i = 0; i < 12; ++i) vals.push_back((i % 16) - 8 + (i % 3));  // within [-8, 7]
    const fx::PackedStream in = pack(vals, 4, c.format);
    const fx::PackedStream out = dwc_words(c, in);
    REQUIRE(out.lanes() == 6);
    REQUIRE(out.size() == 2);
    CHECK(unpack(out, c.format) == vals);
    // lane 0 of output word 1 is channel 6 (the third lane of input word 1)
    CHECK(out.lane(1, 0, true) == in.lane(1, 2, true));
    CHECK_THROWS_AS(dwc_words(c, pack(vals, 6, c.format)), InputError);  // wrong lane count
}

TEST_CASE("dwc: 300 random converters against the bit-level reference", "[kernels][dwc]") {
    std::mt19937_64 rng(0xd3c);
    for (int k = 0; k < 300; ++k) {
        DwcConfig c;
        c.in_lanes = uniform(rng, 1, 12);
        c.out_lanes = uniform(rng, 1, 12);
        c.channels = c.lcm_lanes() * uniform(rng, 1, 3);
        c.format = arith_test::random_format(rng, 1, 40, 0.7);
        const std::size_t pixels = (std::size_t)uniform(rng, 1, 5);
        const Frame vals = arith_test::random_raws(rng, c.format, pixels * c.channels);
        const fx::PackedStream in = pack(vals, c.in_lanes, c.format);
        REQUIRE(in.size() == dwc_words_in(c, pixels));
        const fx::PackedStream out = dwc_words(c, in);
        REQUIRE(out.size() == dwc_words_out(c, pixels));
        REQUIRE(out.lanes() == c.out_lanes);
        REQUIRE(bits_of(out) == bits_of(in));
        REQUIRE(dwc(c, vals) == vals);
    }
}
