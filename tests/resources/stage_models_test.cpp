// Each stage kind's resource model against hand-computed bills (round coefficients from
// resource_fixtures.hpp, the arithmetic in the comments), the FIFO SRL/BRAM switch, and
// monotonicity in the folding.
#include <catch2/catch.hpp>

#include "resources/resource_fixtures.hpp"
#include "graph/stage_kind.hpp"
#include "resources/resource_model_of.hpp"

using namespace hls4pc;
using namespace hls4pc::resources;
using testsupport::mvau_node;
using testsupport::round_model;

TEST_CASE("resources: MVAU: weight memory, LUTs, FFs and DSPs by hand", "[resources][mvau]") {
    const ResourceModel m = round_model();
    const auto& model = resource_model_of("mvau");
    // 64 -> 64 conv, PE 1, SIMD 2, 8-bit input/weight/bias/output, 16-bit product, 32-bit acc.
    // NF = 64, SF = 32.
    //   weights 1*2*8 = 16 b x NF*SF = 2048 words: auto, 2048 > 128 -> BRAM, bram18_for = 2 (2Kx9 x 2)
    //   bias    1*8 = 8 b x NF = 64: auto -> LUTRAM, 8 x ceil(64/64) = 8 LUT
    //   pixel buffer 2*8 = 16 b x SF = 32: LUTRAM 16 LUT
    //   LUT = 300 + 1.0 * PE * (SIMD * (80 + 32) + 32 + 8) + 8 + 16 = 300 + 264 + 24 = 588
    //   FF  = 200 + SIMD*8 + PE*SIMD*(8 + 1*16) + PE*(32 + 8) = 200 + 16 + 48 + 40 = 304
    StageResources r = model.estimate_stage(mvau_node(64, 64, 1, 2), m);
    CHECK(r.res.bram18 == 2);
    CHECK(r.res.lutram == 24);
    CHECK(r.res.lut == Approx(588));
    CHECK(r.res.ff == Approx(304));
    CHECK(r.res.dsp == 0);
    REQUIRE(!r.notes.empty());
    CHECK(r.notes[0].find("BRAM") != std::string::npos);

    // res_type dsp: one DSP48E1 per 8x8 multiply -> 2 DSPs; multiplier LUTs gone:
    //   LUT = 300 + (2 * (0 + 32) + 40) + 24 = 428; FF: products in the DSP -> 200 + 16 + 2*8 + 40 = 272
    r = model.estimate_stage(mvau_node(64, 64, 1, 2, "auto", "dsp"), m);
    CHECK(r.res.dsp == 2);
    CHECK(r.res.lut == Approx(428));
    CHECK(r.res.ff == Approx(272));

    // The accumulator as output (a requant stage after it converts): Q_Out is the identity, no
    // output LUTs: LUT 588 - 8 = 580; the output register is 32 bits: FF 304 - 8 + 32 = 328.
    {
        graph::StageNode n = mvau_node(64, 64, 1, 2);
        auto& c = std::get<kernels::MvauConfig>(n.config);
        c.output = fx::Format::make(c.acc.width, c.acc.int_bits, true, fx::Quant::RND_ZERO, fx::Overflow::WRAP);
        r = model.estimate_stage(n, m);
        CHECK(r.res.lut == Approx(580));
        CHECK(r.res.ff == Approx(328));
    }

    // ram_style block: weights 2 BRAM18, bias 8 b x 64 -> 1 BRAM18; the pixel buffer stays auto (LUTRAM).
    r = model.estimate_stage(mvau_node(64, 64, 1, 2, "block"), m);
    CHECK(r.res.bram18 == 3);
    CHECK(r.res.lutram == 16);

    // PE 4, SIMD 8 (stage 1's transfer layer): weights 4*8*8 = 256 b x 16*8 = 128 words -> auto LUTRAM
    // 256 x 2 = 512; bias 32 b x 16 -> 32; pixel buffer 64 b x 8 -> 64. No BRAM, 608 LUTRAM.
    r = model.estimate_stage(mvau_node(64, 64, 4, 8), m);
    CHECK(r.res.bram18 == 0);
    CHECK(r.res.lutram == 608);
    // ... and in BRAM: 256 b x 128 -> ceil(256/36) = 8; bias 32 b x 16 -> 1.
    r = model.estimate_stage(mvau_node(64, 64, 4, 8, "block"), m);
    CHECK(r.res.bram18 == 9);
    // distributed: weights 16 b x 2048 -> 16 x 32 = 512 LUT.
    r = model.estimate_stage(mvau_node(64, 64, 1, 2, "distributed"), m);
    CHECK(r.res.bram18 == 0);
    CHECK(r.res.lutram == 512 + 8 + 16);
}

TEST_CASE("resources: MVAU: more PE or SIMD, more LUT", "[resources][mvau]") {
    const ResourceModel m = round_model();
    const auto& model = resource_model_of("mvau");
    for (const std::string style : {"auto", "block", "distributed"})
        for (const std::string res : {"lut", "dsp"}) {
            double last_lut = 0, last_dsp = -1;
            for (int pe : {1, 2, 4, 8, 16}) {
                const Resources r = model.estimate(mvau_node(64, 64, pe, 4, style, res), m);
                INFO(style << " " << res << " PE " << pe);
                CHECK(r.lut > last_lut);
                if (res == "lut") CHECK(r.dsp == 0);
                else CHECK(r.dsp > last_dsp);
                last_lut = r.lut;
                last_dsp = r.dsp;
            }
            last_lut = 0;
            for (int simd : {1, 2, 4, 8, 16}) {
                const Resources r = model.estimate(mvau_node(64, 64, 4, simd, style, res), m);
                INFO(style << " " << res << " SIMD " << simd);
                CHECK(r.lut > last_lut);
                last_lut = r.lut;
            }
        }
    // DSP multipliers save LUTs.
    CHECK(model.estimate(mvau_node(64, 64, 8, 8, "block", "dsp"), m).lut <
          model.estimate(mvau_node(64, 64, 8, 8, "block", "lut"), m).lut);
}

TEST_CASE("resources: pixel-wise stages by hand", "[resources][stages]") {
    const ResourceModel m = round_model();
    graph::StageNode n;
    kernels::ReluConfig relu;
    relu.channels = 64;
    relu.simd = 16;
    n.config = relu;
    // 16 lanes x 8 bits: LUT 10 + 128, FF 20 + 128.
    Resources r = resource_model_of("relu").estimate(n, m);
    CHECK(r.lut == 138);
    CHECK(r.ff == 148);

    kernels::RequantConfig rq;
    rq.channels = 64;
    rq.simd = 4;
    rq.input = fx::Format::make(32, 20, true, fx::Quant::RND_ZERO, fx::Overflow::WRAP);  // 12 frac bits
    rq.output = fx::Format::make(8, 5, true, fx::Quant::RND_CONV, fx::Overflow::SAT);    // 3 frac bits
    n.config = rq;
    // Rounds (9 bits dropped: a 23-bit adder) and saturates (an 8-bit select), 4 lanes:
    // LUT 10 + 4 x (1 x 23 + 2 x 8) = 166; FF 20 + 4 x 8 = 52.
    r = resource_model_of("requant").estimate(n, m);
    CHECK(r.lut == 166);
    CHECK(r.ff == 52);
    rq.output = fx::Format::make(8, 5, true, fx::Quant::TRN, fx::Overflow::SAT);  // truncation is wiring
    n.config = rq;
    CHECK(resource_model_of("requant").estimate(n, m).lut == 10 + 4 * 16);
    rq.output = fx::Format::make(8, 5, true, fx::Quant::RND_CONV, fx::Overflow::WRAP);  // wrapping too
    n.config = rq;
    CHECK(resource_model_of("requant").estimate(n, m).lut == 10 + 4 * 23);
    rq.output = fx::Format::make(40, 28, true, fx::Quant::RND_CONV, fx::Overflow::SAT);  // holds the input
    n.config = rq;
    r = resource_model_of("requant").estimate(n, m);
    CHECK(r.lut == 10);  // neither rounds nor overflows: wires and a register
    CHECK(r.ff == 20 + 4 * 40);

    kernels::AddConfig add;
    add.channels = 64;
    add.simd = 4;
    n.config = add;
    // 4 lanes: adder 9 bits + conversion 8 bits a lane -> 10 + 4 * 17 = 78; FF 20 + 32 = 52.
    r = resource_model_of("add").estimate(n, m);
    CHECK(r.lut == 78);
    CHECK(r.ff == 52);

    kernels::MaxPoolConfig mp;
    mp.channels = 64;
    mp.simd = 16;  // SF = 4 words of 128 bits: in FFs (<= 4)
    mp.window = 16;
    n.config = mp;
    // LUT 10 + 16 * 2 * 8 = 266; FF 20 + 128 (output) + 512 (pixel) = 660.
    r = resource_model_of("maxpool").estimate(n, m);
    CHECK(r.lut == 266);
    CHECK(r.ff == 660);
    mp.simd = 2;  // SF = 32 words of 16 bits: auto -> LUTRAM 16 x 1 = 16
    n.config = mp;
    r = resource_model_of("maxpool").estimate(n, m);
    CHECK(r.lutram == 16);
    CHECK(r.lut == 10 + 2 * 2 * 8 + 16);

    kernels::DwcConfig dwc;
    dwc.channels = 12;
    dwc.in_lanes = 4;  // 32 b -> lcm 12 lanes = 96 b -> 48 b (6 lanes)
    dwc.out_lanes = 6;
    n.config = dwc;
    // mux bits: 96 (up to the lcm) + 48 (down to out); counters ceil(log2 3) + ceil(log2 2) = 2 + 1.
    // LUT 10 + 144 + 3 = 157; FF 20 + 96 + 3 = 119.
    r = resource_model_of("dwc").estimate(n, m);
    CHECK(r.lut == 157);
    CHECK(r.ff == 119);

    kernels::LabelSelectConfig ls;
    ls.num_classes = 40;
    ls.pe = 4;
    ls.num_top = 1;
    n.config = ls;
    // LUT 10 + 4 * 1 * 8 + 1 * (8 + 8) = 58; FF 20 + (16 + 32) = 68.
    r = resource_model_of("label_select").estimate(n, m);
    CHECK(r.lut == 58);
    CHECK(r.ff == 68);

    graph::SplitConfig sp;
    sp.lanes = 3;
    sp.format = fx::Format::make(8, 2, true);
    n.config = sp;
    r = resource_model_of("split").estimate(n, m);
    CHECK(r.lut == 10);
    CHECK(r.ff == 20 + 24);
}

TEST_CASE("resources: grouper by hand", "[resources][grouper]") {
    const ResourceModel m = round_model();
    kernels::GrouperConfig c;
    c.N = 512;
    c.G = 256;
    c.S = 16;
    c.PEs = 4;
    c.D = 32;
    c.WL = 8;
    c.IWL = 2;
    c.feature = fx::Format::make(8, 3, true);
    graph::StageNode n;
    n.config = c;
    // banks ceil(4/2) = 2 of 256 words:
    //   points 24 b -> 1 BRAM18 a bank = 2; distances 32 b -> 2; indices 16 b -> 2;
    //   features 256 b x 512 -> ceil(256/36) = 8; URS order 16 b x 512 -> 1.       = 15 BRAM18
    // PE: 3 x 32 + 2 x 32 + 3 x mult(32,32) = 96 + 64 + 3 x 1344 = 4192 LUT, 7 x 32 = 224 FF
    //   (mult(32,32) = 2 x 64 x ceil(64/6) - 64 = 1344)
    // selection: 2 x 4 x 48 = 384 LUT, 1 x 5 x 48 = 240 FF; output 2x256 + 256 + 24 = 792 FF.
    // LUT = 4 x 4192 + 384 + 100 = 17252; FF = 4 x 224 + 240 + 792 + 100 = 2028.
    StageResources r = resource_model_of("grouper").estimate_stage(n, m);
    CHECK(r.res.bram18 == 15);
    CHECK(r.res.lut == Approx(17252));
    CHECK(r.res.ff == Approx(2028));
    CHECK(r.res.dsp == 0);
    CHECK(grouper_pe_cost(c, m).lut == Approx(4192));

    // Squarers in DSPs: 3 x 4 DSP48E1 a PE (32 x 32 = 2 x 2 tiles of 25 x 18).
    ResourceModel md = m;
    md.stage<GrouperCoeffs>("grouper").pe_multiplier = "dsp";
    r = resource_model_of("grouper").estimate_stage(n, md);
    CHECK(r.res.dsp == 4 * 12);
    CHECK(r.res.lut == Approx(4 * 160 + 384 + 100));

    // More PEs, more of everything the PEs cost.
    double last = 0;
    for (int x : {1, 2, 4, 8, 16}) {
        c.PEs = x;
        n.config = c;
        const double lut = resource_model_of("grouper").estimate(n, m).lut;
        CHECK(lut > last);
        last = lut;
    }
}

TEST_CASE("resources: FIFO: SRL up to the threshold depth, BRAM above", "[resources][fifo]") {
    const ResourceModel m = round_model();  // srl_max_depth 256
    // 64 b x 256: SRL, 64 x ceil(256/32) = 512 LUTRAM; control 2 x 8 = 16 LUT; FF 64 + 16.
    FifoEstimate f = fifo_resources(m, 64, 256);
    CHECK(f.implementation == "srl");
    CHECK(f.res.lutram == 512);
    CHECK(f.res.lut == 512 + 16);
    CHECK(f.res.ff == 64 + 16);
    CHECK(f.res.bram18 == 0);
    // 64 b x 257: BRAM, bram18_for(64, 257) = 512x36 x 2 wide = 2; no LUTRAM; control 2 x 9.
    f = fifo_resources(m, 64, 257);
    CHECK(f.implementation == "bram");
    CHECK(f.res.bram18 == 2);
    CHECK(f.res.lutram == 0);
    CHECK(f.res.lut == 18);
    // 8 b x 2 (a shallow FIFO): one SRL a bit.
    f = fifo_resources(m, 8, 2);
    CHECK(f.implementation == "srl");
    CHECK(f.res.lutram == 8);
    // No FIFO.
    f = fifo_resources(m, 8, 0);
    CHECK(f.implementation == "none");
    CHECK(f.res.lut == 0);
    CHECK(f.res.ff == 0);
    // The threshold is data: raise it and the 257-deep FIFO becomes an SRL.
    ResourceModel deep = m;
    deep.fifo.srl_max_depth = 1024;
    CHECK(fifo_resources(deep, 64, 257).implementation == "srl");
    CHECK(fifo_resources(deep, 64, 257).res.lutram == 64 * 9);
}

TEST_CASE("resources: every stage kind has a resource model", "[resources][stages]") {
    for (const auto* kind : graph::all_stage_kinds()) CHECK(&resource_model_of(kind->name) == kind->resources);
    CHECK_THROWS_AS(resource_model_of("fps"), std::logic_error);
}
