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

    // Adder-tree pipeline registers, a register every 2 levels: SIMD 16 -> a 4-level tree, level 2
    // registered: ceil(16/4) = 4 sums of min(32, 16 + 2) = 18 bits = 72 FF a PE. PE 2: +144.
    {
        ResourceModel mt = m;
        mt.stage<MvauCoeffs>("mvau").tree_levels_per_stage = 2;
        const double with = model.estimate(mvau_node(64, 64, 2, 16), mt).ff;
        const double without = model.estimate(mvau_node(64, 64, 2, 16), m).ff;
        CHECK(with - without == Approx(144));
        // SIMD 2: a one-level tree, nothing registered inside it.
        CHECK(model.estimate(mvau_node(64, 64, 1, 2), mt).ff == Approx(304));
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

TEST_CASE("resources: MVAU as written: the library's unpartitioned weightMem, FCMac's rolled loops", "[resources][mvau]") {
    const ResourceModel m = round_model();
    const auto& model = resource_model_of("mvau");
    // Conv1D_pointwise_mac, PE 4, SIMD 8, 64 -> 64: weightMem[4][8][128] unpartitioned = one
    // memory of 8 b x 4096 words: auto, > 128 -> BRAM, bram18_for(8, 4096) = 2 (4Kx4 x 2 or 2Kx9 x 2);
    // biasMem[4][16] = 8 b x 64 -> 8 LUTRAM; pixel buffer 64 b x 8 -> 64 LUTRAM. (FINN's shape,
    // ideal: 256 b x 128 in LUTRAM, 0 BRAM18, test above.)
    graph::StageNode n = mvau_node(64, 64, 4, 8);
    n.latency.schedule = graph::ScheduleSource::AsWritten;
    StageResources r = model.estimate_stage(n, m);
    CHECK(r.res.bram18 == 2);
    CHECK(r.res.lutram == 8 + 64);
    // The lanes are unrolled all the same: the LUTs other than memory match the ideal's.
    const Resources ideal = model.estimate(mvau_node(64, 64, 4, 8), m);
    CHECK(r.res.lut - r.res.lutram == Approx(ideal.lut - ideal.lutram));

    // FCMac, PE 4, SIMD 8, 64 -> 64, as written: one MAC lane, one accumulator (rolled loops).
    //   weightMem complete dim=2: 8 banks of 8 b x 4*16*8 = 512 -> 8 x bram18_for(8, 512) = 8 BRAM18;
    //   biasMem complete dim=2: 16 banks of 8 b x 4 words, 8 x ceil(4/64) = 8 LUTRAM each = 128;
    //   macRegisters complete dim=1: 4 banks of 32 b x 16 -> 4 x 32 = 128 LUTRAM.
    //   LUT = 300 + (1 x (80 + 32) + 1 x 32 + 4 x 8) + 128 + 128 = 732
    //   FF  = 200 + 8 x 8 + 1 x (8 + 16) + 1 x 32 + 4 x 8 = 352
    graph::StageNode fc = mvau_node(64, 64, 4, 8);
    std::get<kernels::MvauConfig>(fc.config) = kernels::MvauConfig::fc(64, 64, 4, 8);
    fc.latency.schedule = graph::ScheduleSource::AsWritten;
    r = model.estimate_stage(fc, m);
    CHECK(r.res.bram18 == 8);
    CHECK(r.res.lutram == 128 + 128);
    CHECK(r.res.lut == Approx(732));
    CHECK(r.res.ff == Approx(352));
    // Its folding does not buy lanes: PE 1, SIMD 1 has the same datapath.
    graph::StageNode fc1 = fc;
    std::get<kernels::MvauConfig>(fc1.config) = kernels::MvauConfig::fc(64, 64, 1, 1);
    const Resources small = model.estimate(fc1, m);
    CHECK(small.lut - small.lutram < r.res.lut - r.res.lutram);  // only the PE output conversions differ
    CHECK(small.lut - small.lutram == Approx(300 + 112 + 32 + 8));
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

TEST_CASE("resources: grouper by hand: grouper_urs and grouper_fps as written", "[resources][grouper]") {
    const ResourceModel m = round_model();  // grouper buffers in BRAM (ram_style block)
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
    // grouper_urs, X = 4, banks of ceil(512/4) = 128 words:
    //   pts 24 b x 128 -> 1 a bank (512x36) = 4; dists 32 b -> 4; idxs 16 b -> 4;
    //   emb_buf Embedding<32> of 32-bit features, [N][D] cyclic on N: 32 b x 128*32 = 4096
    //   words a bank -> 8 (4Kx4 x 8, or 2Kx9 4 x 2, ...) x 4 = 32; sampled_idx 16 b x 256 -> 1.  = 45 BRAM18
    // idx_array[512] of 16 b, complete: 8192 FF; read sites 3X = 12 (swap: i, i+offset; copy),
    //   each a 512:1 mux a bit, 0.25 x 512 = 128 LUT: 12 x 16 x 128 = 24576; write sites 3X = 12
    //   (init, swap x 2): a 12:1 data mux a bit, 3 LUT: 512 x 16 x 3 = 24576; decoders
    //   ceil(9 index bits / 5) = 2 LUT a register a site: 512 x 12 x 2 = 12288.     = 61440 LUT
    // PE, narrowed: acc_t ap_fixed<32,22> has 10 fraction bits, the point 6 -> differences of
    //   2 + 6 + 1 = 9 bits, squares 18, sum min(20, 22 + 12) = 20:
    //   LUT 3 x 9 + 2 x 20 + 3 x mult(9,9) = 27 + 40 + 3 x 90 = 337 (mult: 2 x 18 x 3 - 18 = 90);
    //   FF 3 x 9 + 3 x 18 + 20 = 101.
    // selection: 2 x 4 x 48 = 384 LUT, 5 x 48 = 240 FF; output Embedding<64> + Embedding<32> of
    //   32 b + the center 24 b = 3096 FF.
    // LUT = 61440 + 4 x 337 + 384 + 100 = 63272; FF = 8192 + 4 x 101 + 240 + 3096 + 100 = 12032.
    StageResources r = resource_model_of("grouper").estimate_stage(n, m);
    CHECK(r.res.bram18 == 45);
    CHECK(r.res.lut == Approx(63272));
    CHECK(r.res.ff == Approx(12032));
    CHECK(r.res.dsp == 0);
    CHECK(grouper_pe_cost(c, m).lut == Approx(337));
    CHECK(grouper_pe_cost(c, m).ff == Approx(101));

    // knn.res_type dsp: each 9 x 9 squarer one DSP48E1 -> 3 a PE; the PE keeps 67 LUT.
    graph::StageNode nd = n;
    nd.res_type = "dsp";
    r = resource_model_of("grouper").estimate_stage(nd, m);
    CHECK(r.res.dsp == 4 * 3);
    CHECK(r.res.lut == Approx(61440 + 4 * 67 + 384 + 100));

    // A wider point format narrows less: WL 16, IWL 4 -> 12 fraction bits, acc_t keeps 10:
    // differences 4 + 10 + 1 = 15 bits, sum min(32, 22 + 20) = 32 -> PE LUT 45 + 64 + 3 x mult(15,15)
    // (2 x 30 x 5 - 30 = 270) = 919.
    {
        kernels::GrouperConfig w = c;
        w.WL = 16;
        w.IWL = 4;
        CHECK(grouper_pe_cost(w, m).lut == Approx(919));
    }

    // grouper_fps: pts, dists, idxs, dist_buf cyclic X (4 x 4 = 16); emb_buf complete dim=2: 32
    // banks of 32 b x 512 -> 1 each = 32; sampled 24 b x 256 -> 1; fps_idx 16 b x 256 -> 1.  = 50
    // No register array. X + 1 = 5 PEs (1685 LUT, 505 FF); 2X + 1 = 9 compare-selects
    // (864 LUT, 10 x 48 = 480 FF); output 3096 FF.
    c.sampling = kernels::Sampling::FPS;
    n.config = c;
    r = resource_model_of("grouper").estimate_stage(n, m);
    CHECK(r.res.bram18 == 50);
    CHECK(r.res.lut == Approx(5 * 337 + 864 + 100));
    CHECK(r.res.ff == Approx(5 * 101 + 480 + 3096 + 100));

    // More PEs, more of everything the PEs cost (URS: the register array's muxes too).
    c.sampling = kernels::Sampling::URS;
    double last = 0;
    for (int x : {1, 2, 4, 8, 16}) {
        c.PEs = x;
        n.config = c;
        const double lut = resource_model_of("grouper").estimate(n, m).lut;
        CHECK(lut > last);
        last = lut;
    }
}

TEST_CASE("resources: register arrays (partitioned complete, indexed by a variable) by hand", "[resources][bram]") {
    const ResourceModel m = round_model();  // 0.25 LUT a mux input, 5 index bits a decoder LUT
    // 64 x 8 b, 2 read sites, 1 write site: 512 FF; reads 2 x 8 x 16 = 256; one write site needs
    // no data mux; decoders ceil(6 / 5) = 2 a register: 128.
    Resources r = register_array_resources(m.memory, 8, 64, 2, 1);
    CHECK(r.ff == 512);
    CHECK(r.lut == Approx(256 + 0 + 128));
    CHECK(r.bram18 == 0);
    // 2 write sites: a 2:1 data mux a bit (0.5 LUT): + 64 x 8 x 0.5 = 256, decoders x 2.
    r = register_array_resources(m.memory, 8, 64, 2, 2);
    CHECK(r.lut == Approx(256 + 256 + 256));
    CHECK(mux_luts(m.memory, 1) == 0);
    CHECK(mux_luts(m.memory, 16) == Approx(4));  // UG474: a 16:1 mux in a slice's 4 LUTs
}

TEST_CASE("resources: FIFO: a shift register when shallow or small, else a memory (Vitis HLS autosrl)", "[resources][fifo]") {
    const ResourceModel m = round_model();  // auto_srl_max_depth 2, auto_srl_max_bits 1024
    // 32 b x 32 = 1024 bits: SRL, 32 x ceil(32/32) = 32 LUTRAM; control 2 x 5 = 10 LUT; FF 32 + 10.
    FifoEstimate f = fifo_resources(m, 32, 32);
    CHECK(f.implementation == "srl");
    CHECK(f.res.lutram == 32);
    CHECK(f.res.lut == 32 + 10);
    CHECK(f.res.ff == 32 + 10);
    CHECK(f.res.bram18 == 0);
    // 32 b x 33 = 1056 bits, deeper than 2: a memory; 33 <= 128 words -> LUTRAM, 32 x ceil(33/64) = 32.
    f = fifo_resources(m, 32, 33);
    CHECK(f.implementation == "lutram");
    CHECK(f.res.lutram == 32);
    CHECK(f.res.bram18 == 0);
    // 64 b x 257: a memory deeper than 128 -> BRAM, bram18_for(64, 257) = 512x36 x 2 wide = 2;
    // no LUTRAM; control 2 x 9.
    f = fifo_resources(m, 64, 257);
    CHECK(f.implementation == "bram");
    CHECK(f.res.bram18 == 2);
    CHECK(f.res.lutram == 0);
    CHECK(f.res.lut == 18);
    // The wide FIFO, 4096 b x 255: block RAM, ceil(4096/36) = 114 RAMB18, not 32.8k
    // LUTs of shift register.
    f = fifo_resources(m, 4096, 255);
    CHECK(f.implementation == "bram");
    CHECK(f.res.bram18 == 114);
    CHECK(f.res.lutram == 0);
    // 4096 b x 2 (HLS's default depth): a shift register whatever its width, 4096 LUTRAM.
    f = fifo_resources(m, 4096, 2);
    CHECK(f.implementation == "srl");
    CHECK(f.res.lutram == 4096);
    // No FIFO.
    f = fifo_resources(m, 8, 0);
    CHECK(f.implementation == "none");
    CHECK(f.res.lut == 0);
    CHECK(f.res.ff == 0);
    // The thresholds are data: raise the bits and the 257-deep FIFO becomes an SRL.
    ResourceModel big = m;
    big.fifo.auto_srl_max_bits = 64 * 257;
    CHECK(fifo_resources(big, 64, 257).implementation == "srl");
    CHECK(fifo_resources(big, 64, 257).res.lutram == 64 * 9);
}

TEST_CASE("resources: every stage kind has a resource model", "[resources][stages]") {
    for (const auto* kind : graph::all_stage_kinds()) CHECK(&resource_model_of(kind->name) == kind->resources);
    CHECK_THROWS_AS(resource_model_of("fps"), std::logic_error);
}
