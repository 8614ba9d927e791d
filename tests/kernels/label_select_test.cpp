// Label select (FINN LabelSelect_Batch) against the golden sort formulation; ties, the
// minimum-value corner, top-k and validation.
#include <catch2/catch.hpp>

#include <random>

#include "golden/elementwise_golden.hpp"
#include "kernels/arith_random.hpp"
#include "kernels/label_select.hpp"

using namespace hls4pc;
using namespace hls4pc::kernels;
using arith_test::uniform;

TEST_CASE("label_select: validate", "[kernels][label_select]") {
    LabelSelectConfig c;
    c.num_classes = 40;
    c.pe = 3;
    CHECK_THROWS_WITH(c.validate("top"), Catch::Contains("top") && Catch::Contains("PECount 3 does not divide NumClasses 40"));
    c.pe = 4;
    c.num_top = 41;
    CHECK_THROWS_WITH(c.validate(), Catch::Contains("NumTop 41"));
    c.num_top = 5;
    c.label_bits = 5;
    CHECK_THROWS_WITH(c.validate(), Catch::Contains("label_bits 5") && Catch::Contains("39"));
    c.label_bits = 6;
    CHECK_NOTHROW(c.validate());
    CHECK(c.output_format().str() == "ap_uint<6>");
    CHECK(c.words_in() == 10);
}

TEST_CASE("label_select: argmax, ties to the lowest index, top-k order", "[kernels][label_select]") {
    LabelSelectConfig c;
    c.num_classes = 6;
    c.input = fx::Format::make(8, 8, true);
    CHECK(label_select(c, {1, 5, 3, 5, -2, 0}) == Frame{1});           // tie 1/3 -> 1
    CHECK(label_select(c, {-7, -5, -9, -5, -100, -6}) == Frame{1});    // all negative
    c.num_top = 4;
    CHECK(label_select(c, {1, 5, 3, 5, -2, 3}) == Frame{1, 3, 2, 5});  // highest first, ties by index
    // Two vectors in one frame.
    c.num_top = 1;
    CHECK(label_select(c, {0, 0, 0, 0, 0, 1, 9, 0, 0, 0, 0, 0}) == Frame{5, 0});
}

TEST_CASE("label_select: a score equal to the format minimum never enters (FINN)", "[kernels][label_select]") {
    LabelSelectConfig c;
    c.num_classes = 4;
    c.num_top = 3;
    c.input = fx::Format::make(8, 8, true);
    // Only class 2 beats -128; the other positions keep label 0.
    CHECK(label_select(c, {-128, -128, -127, -128}) == Frame{2, 0, 0});
    c.num_top = 1;
    CHECK(label_select(c, {-128, -128, -128, -128}) == Frame{0});
}

TEST_CASE("label_select: 2000 random vectors against the golden", "[kernels][label_select][golden]") {
    std::mt19937_64 rng(0x1abe1);
    int bad = 0;
    for (int k = 0; k < 2000; ++k) {
        LabelSelectConfig c;
        c.pe = uniform(rng, 1, 5);
        c.num_classes = c.pe * uniform(rng, 1, 12);
        c.num_top = uniform(rng, 1, std::min(c.num_classes, 6));
        c.input = arith_test::random_format(rng, 1, 10, 0.8);  // narrow: many ties and minima
        c.validate();
        const Frame in = arith_test::random_raws(rng, c.input, (std::size_t)uniform(rng, 1, 3) * c.num_classes);
        const auto g = golden::label_select(in, c.num_classes, c.num_top, golden::fmt_of(c.input));
        if (label_select(c, in) != g && ++bad <= 3)
            UNSCOPED_INFO("classes " << c.num_classes << " top " << c.num_top << " " << c.input.str());
    }
    CHECK(bad == 0);
}
