#include <catch2/catch.hpp>

#include "fixed/format.hpp"
#include "util/error.hpp"

using hls4pc::InputError;
using hls4pc::fx::Format;
using hls4pc::fx::Overflow;
using hls4pc::fx::Quant;

TEST_CASE("format: HLS spellings parse to the right fields and print back the same", "[fixed][format]") {
    struct Case {
        const char* text;
        int w, i;
        bool s;
        Quant q;
        Overflow o;
    };
    const Case cases[] = {
        {"ap_fixed<8,1>", 8, 1, true, Quant::TRN, Overflow::WRAP},
        {"ap_fixed<8,1,AP_RND_ZERO,AP_WRAP>", 8, 1, true, Quant::RND_ZERO, Overflow::WRAP},
        {"ap_ufixed<16,8,AP_TRN,AP_SAT>", 16, 8, false, Quant::TRN, Overflow::SAT},
        {"ap_int<8>", 8, 8, true, Quant::TRN, Overflow::WRAP},
        {"ap_uint<16>", 16, 16, false, Quant::TRN, Overflow::WRAP},
        {"ap_fixed<32,22>", 32, 22, true, Quant::TRN, Overflow::WRAP},
        {"ap_fixed<6,-2,AP_RND_CONV,AP_SAT_SYM>", 6, -2, true, Quant::RND_CONV, Overflow::SAT_SYM},
        {"ap_fixed<4,9,AP_RND_INF,AP_WRAP_SM>", 4, 9, true, Quant::RND_INF, Overflow::WRAP_SM},
        {"ap_ufixed<3,0,AP_RND_MIN_INF,AP_SAT_ZERO>", 3, 0, false, Quant::RND_MIN_INF, Overflow::SAT_ZERO},
        {"ap_fixed<64,10,AP_TRN_ZERO>", 64, 10, true, Quant::TRN_ZERO, Overflow::WRAP},
        {"ap_fixed<12,4,AP_RND>", 12, 4, true, Quant::RND, Overflow::WRAP},
    };
    for (const auto& c : cases) {
        INFO(c.text);
        const Format f = Format::parse(c.text);
        CHECK(f.width == c.w);
        CHECK(f.int_bits == c.i);
        CHECK(f.is_signed == c.s);
        CHECK(f.quant == c.q);
        CHECK(f.overflow == c.o);
        CHECK(f.str() == c.text);
        CHECK(Format::parse(f.str()) == f);
    }
}

TEST_CASE("format: tolerated variants normalise", "[fixed][format]") {
    CHECK(Format::parse(" ap_fixed< 8 , 1 , RND_ZERO , WRAP > ").str() == "ap_fixed<8,1,AP_RND_ZERO,AP_WRAP>");
    CHECK(Format::parse("ap_fixed<8,1,AP_TRN,AP_WRAP,0>") == Format::parse("ap_fixed<8,1>"));
    CHECK(Format::make(8, 3, false, Quant::RND, Overflow::SAT).str() == "ap_ufixed<8,3,AP_RND,AP_SAT>");
}

TEST_CASE("format: malformed strings are errors that quote the text", "[fixed][format]") {
    const char* bad[] = {"ap_fixed<0,1>",
                         "ap_fixed<8>",
                         "ap_fixed<8,1,AP_ROUND>",
                         "ap_fixed<8,1,AP_TRN,AP_CLAMP>",
                         "garbage",
                         "",
                         "ap_fixed<8,1",
                         "ap_fixed<a,1>",
                         "ap_fixed<8,1.5>",
                         "ap_int<8,2>",
                         "ap_float<8,1>",
                         "ap_fixed<65,1>",
                         "ap_ufixed<64,1>",
                         "ap_ufixed<8,1,AP_TRN,AP_WRAP_SM>",
                         "ap_fixed<8,1,AP_TRN,AP_SAT,3>",
                         "ap_fixed<8,2000>",
                         "ap_fixed<8,1,AP_TRN,AP_WRAP,0,9>",
                         "ap_fixed<<8,1>>"};
    for (const char* text : bad) {
        INFO("'" << text << "'");
        CHECK_THROWS_AS(Format::parse(text), InputError);
        CHECK_THROWS_WITH(Format::parse(text), Catch::Contains("'" + std::string(text) + "'"));
    }
    CHECK_THROWS_WITH(Format::parse("ap_fixed<8,1,AP_ROUND>"), Catch::Contains("AP_RND_ZERO"));
}

TEST_CASE("format: range and value helpers", "[fixed][format]") {
    const Format s = Format::parse("ap_fixed<8,1>");
    CHECK(s.min_raw() == -128);
    CHECK(s.max_raw() == 127);
    CHECK(s.to_double(-128) == -1.0);
    CHECK(s.to_double(64) == 0.5);
    const Format u = Format::parse("ap_ufixed<63,63>");
    CHECK(u.max_raw() == INT64_MAX);
    CHECK(Format::parse("ap_fixed<64,64>").min_raw() == INT64_MIN);
}
