// Every stage kind's cycles a frame under the ideal and the as-written schedule, derived by
// hand from the rules of docs/schedules.md and the numbers of hw_config/operator_latency.yaml
// (usable time a cycle at 100 MHz: Vivado HLS 10 x (1 - 1.25/10) = 8.75 ns, Vitis HLS
// 10 x (1 - 2.7/10) = 7.30 ns; add 8/16/32/64 bits 2.33/2.33/2.90/3.79 ns; compare 32 bits
// 3.15 ns, 16 bits 3.02, 8 bits 2.94; select 2.07; a mux level 1.0; LUT multiply 8 bits 3.5;
// DSP multiply 32 bits 2 cycles; block RAM read 1 cycle; urem 16 bits 20 cycles; 2 ports a bank;
// a loop's entry 1 cycle).
// The rules used below:
//   chain cycles  = ceil(sum of delays / usable) + registered latencies;
//   read phase    = port cycles of the busiest read bank (block RAM: data a cycle after the
//                   last address, so n port cycles -> n); registers: 0;
//   iteration     = max(1, stream accesses, read phase + chain + write port cycles);
//   unpipelined   = trips x iteration + children + 1; pipelined = (trips-1) x II + iteration;
//   a constant trip-1 loop joins its parent; as-written frame = the loops' sum;
//   ideal         = section 8's iterations at latency.ii + latency.depth.
#include <catch2/catch.hpp>

#include "graph/graph.hpp"
#include "timing/latency_model.hpp"

using namespace hls4pc;

namespace {

graph::StageNode node(graph::StageConfig c, std::uint64_t pixels, int depth, graph::ScheduleSource s,
                      graph::HlsTool tool = graph::HlsTool::VivadoHls2019_2) {
    static const auto ops = graph::load_operator_latency(graph::default_operator_latency_path());
    graph::StageNode n;
    n.name = "t";
    n.config = std::move(c);
    n.pixels_in = pixels;
    n.latency.ii = 1;
    n.latency.depth = depth;
    n.latency.schedule = s;
    n.latency.tool = tool;
    n.latency.clock_mhz = 100;
    n.latency.ops = ops;
    return n;
}

std::uint64_t cycles(const graph::StageNode& n) { return timing::latency_model(n.kind()).schedule(n).busy_cycles(); }

std::uint64_t ideal(graph::StageConfig c, std::uint64_t pixels, int depth) {
    return cycles(node(std::move(c), pixels, depth, graph::ScheduleSource::Ideal));
}
std::uint64_t written(graph::StageConfig c, std::uint64_t pixels, int depth,
                      graph::HlsTool tool = graph::HlsTool::VivadoHls2019_2) {
    return cycles(node(std::move(c), pixels, depth, graph::ScheduleSource::AsWritten, tool));
}

constexpr auto kVitis = graph::HlsTool::VitisHls2022_2;

}  // namespace

TEST_CASE("schedules by hand: ReLU (Relu1D, PIPELINE II=1)", "[timing][schedule]") {
    kernels::ReluConfig c;
    c.channels = 64;
    c.simd = 8;
    // 512 pixels x 8 words = 4096 trips; compare+select 8 bits 5.01 ns: 1 cycle an iteration,
    // II 1: (4096-1) x 1 + 1 = 4096. Ideal 4096 + depth 2.
    CHECK(written(c, 512, 2) == 4096);
    CHECK(written(c, 512, 2, kVitis) == 4096);
    CHECK(ideal(c, 512, 2) == 4098);
    c.channels = 32;
    c.simd = 32;  // 100 pixels x 1 word: 100; ideal 100 + 2
    CHECK(written(c, 100, 2) == 100);
    CHECK(ideal(c, 100, 2) == 102);
}

TEST_CASE("schedules by hand: requant (the simulator's glue, PIPELINE II=1)", "[timing][schedule]") {
    kernels::RequantConfig c;
    c.channels = 64;
    c.simd = 8;
    c.input = fx::Format::make(32, 20, true, fx::Quant::RND_ZERO, fx::Overflow::WRAP);  // an accumulator
    c.output = fx::Format::make(8, 5, true, fx::Quant::RND_CONV, fx::Overflow::SAT);
    // 512 pixels x 8 words = 4096 trips. A lane: rounding add on the 23 kept bits (-> the 32-bit
    // row, 2.90 ns) + range compare 23 bits (3.15) + saturating select (2.07) = 8.12 ns.
    // Vivado HLS: 8.12 <= 8.75, 1 cycle: (4096-1) x 1 + 1 = 4096. Vitis HLS: 8.12 > 7.30, an
    // iteration of 2 cycles at II 1: 4095 + 2 = 4097. Ideal 4096 + depth 2.
    CHECK(written(c, 512, 2) == 4096);
    CHECK(written(c, 512, 2, kVitis) == 4097);
    CHECK(ideal(c, 512, 2) == 4098);
    // AP_WRAP: no compare/select, the add alone (2.90 ns) is 1 cycle with both tools.
    c.output = fx::Format::make(8, 5, true, fx::Quant::RND_CONV, fx::Overflow::WRAP);
    CHECK(written(c, 512, 2, kVitis) == 4096);
    // One word a pixel (SIMD = C = 16): 100 pixels, 100 trips; ideal 100 + 2.
    c.channels = 16;
    c.simd = 16;
    CHECK(written(c, 100, 2) == 100);
    CHECK(written(c, 100, 2, kVitis) == 100);
    CHECK(ideal(c, 100, 2) == 102);
}

TEST_CASE("schedules by hand: max-pool (MaxPool1D, PIPELINE II=SF)", "[timing][schedule]") {
    kernels::MaxPoolConfig c;
    c.channels = 64;
    c.simd = 16;  // SF 4
    c.window = 16;
    // 4096 pixels x 4 words = 16384 trips at II 4 (the pragma); an iteration: buffer read 1
    // + compare/select 5.01 ns 1 + buffer write 1 = 3: (16384-1) x 4 + 3 = 65535.
    // Ideal (ii fold = 4): 16384 x 4 + depth 3 = 65539.
    auto n = node(c, 4096, 3, graph::ScheduleSource::AsWritten);
    n.latency.ii_fold = true;
    CHECK(cycles(n) == 65535);
    n.latency.schedule = graph::ScheduleSource::Ideal;
    CHECK(cycles(n) == 65539);
    c.channels = 8;
    c.simd = 8;
    c.window = 2;  // SF 1: 10 trips at II 1: 9 + 3 = 12; ideal 10 + 3
    CHECK(written(c, 10, 3) == 12);
    CHECK(ideal(c, 10, 3) == 13);
}

TEST_CASE("schedules by hand: MVAU conv (Conv1D_pointwise_mac, unpartitioned weightMem)", "[timing][schedule]") {
    auto c = kernels::MvauConfig::conv(3, 32, 2, 3);  // the embedding layer: NF 16, SF 1
    // 512 pixels x 16 x 1 = 8192 trips; PE x SIMD = 6 weight reads on one 2-port memory: II 3.
    // Iteration: read phase 3 + (mul 3.5 + 3 adds of 32 bits 8.7 = 12.2 ns: 2) = 5.
    // (8192-1) x 3 + 5 = 24578. Ideal 8192 + depth 8 = 8200.
    CHECK(written(c, 512, 8) == 24578);
    CHECK(written(c, 512, 8, kVitis) == 24578);
    CHECK(ideal(c, 512, 8) == 8200);
    c = kernels::MvauConfig::conv(64, 64, 4, 1);  // NF 16, SF 64, 10 pixels: 10240 trips
    // 4 reads: II 2; iteration 2 + (3.5 + 2.9 = 6.4 ns: 1) = 3: 10239 x 2 + 3 = 20481.
    CHECK(written(c, 10, 8) == 20481);
    CHECK(ideal(c, 10, 8) == 10248);
}

TEST_CASE("schedules by hand: MVAU FC (FCMac, no PIPELINE)", "[timing][schedule]") {
    auto c = kernels::MvauConfig::fc(256, 512, 1, 1);  // fc1: NF 512, SF 256; loop_pe/loop_simd trip 1
    // loop_init_ne: 512 x (biasMem read 1 + macRegisters write 1 = 2) + 1 = 1025.
    // loop_ne (loop_pe, loop_simd joined): macRegisters/weightMem read 1 + mul+add 6.4 ns 1 +
    //   write 1 = 3: 512 x 3 + 1 = 1537; loop_dim: 256 x (stream read 1) + 256 x 1537 + 1 = 393729.
    // loop_output_ne, PIPELINE: read 1 + select 1 = 2: 511 + 2 = 513. Sum 395267.
    // Ideal: 512 x 256 + depth 8 = 131080.
    CHECK(written(c, 1, 8) == 395267);
    CHECK(ideal(c, 1, 8) == 131080);
    // Vitis HLS pipelines loop_init_ne (512 >= 64, innermost): 511 + 2 = 513; loop_ne (innermost
    // once its trip-1 loops join it): II 1, 511 + 3 = 514; loop_dim holds it: 256 + 256 x 514
    // + 1 = 131841; output 513. Sum 132867.
    CHECK(written(c, 1, 8, kVitis) == 132867);
    c = kernels::MvauConfig::fc(8, 4, 2, 4);  // NF 2, SF 2
    // init: 2 x (biasMem 2 reads on one bank: 1, + write 1 = 2) + 1 = 5.
    // loop_simd: 4 x (weightMem read 1 + 6.4 ns 1 = 2) + 1 = 9; loop_pe: 2 x (read 1 + write 1)
    // + 2 x 9 + 1 = 23; loop_ne: 2 x 1 + 2 x 23 + 1 = 49; loop_dim: 2 x 1 + 2 x 49 + 1 = 101.
    // output: II 1, 1 + 2 = 3. Sum 109. Ideal 2 x 2 + 8 = 12.
    CHECK(written(c, 1, 8) == 109);
    CHECK(ideal(c, 1, 8) == 12);
}

TEST_CASE("schedules by hand: the PointMLP-Lite grouper (grouper_urs, N 512, G 256, K 16, X 4)", "[timing][schedule]") {
    kernels::GrouperConfig c;
    c.N = 512;
    c.G = 256;
    c.S = 16;
    c.PEs = 4;
    // Vivado HLS 2019.2, nothing pipelined:
    //   read    128 x 4 (4 reads of each stream) + 1 = 513
    //   init    128 x 1 + 1 = 129
    //   shuffle 128 x (urem 20 + ceil((4 x 2.33 + 36 mux levels x 1.0) / 8.75) = 6) + 1 = 3329
    //   sample  64 x (mux 9 ns: 2 + 4 writes on sampled_idx: 2) + 1 = 257
    //   group   256 x (center 3 + dist + select + emit) + 1, with
    //     dist   128 x (pts read 1 + 2.9 + 2 x 3.79 = 10.48 ns: 2, + DSP multiply 2, + dists
    //            writes 4 on one block bank: 2 = 7) + 1 = 897
    //     select 16 x (swap 2) + sum_k (ceil((512-k)/4) x 5 + 1) + 1 = 32 + 5 x 2024 + 16 + 1 = 10169
    //            (scan: 4 reads of one bank 2 + 4 x (3.15 + 2.07) = 20.88 ns: 3 -> 5)
    //     emit   4 x (idxs/emb_buf reads 2 + feature read 1 + mux 1 = 4, 4 stream writes) + 1 = 17
    //          = 256 x 11086 + 1 = 2838017
    //   sum 2842245. Ideal: 512 + 1023 + 256 x (128 + 2024 + 16) + depth 4 = 556547.
    CHECK(written(c, 512, 4) == 2842245);
    CHECK(ideal(c, 512, 4) == 556547);
    // Vitis HLS 2022.2 pipelines the innermost loops of >= 64 trips:
    //   read II 4: 127 x 4 + 4 = 512; init 127 + 1 = 128; shuffle II ceil(45.32/7.3) = 7,
    //   iteration 20 + 7 = 27: 127 x 7 + 27 = 916; sample II 2: 63 x 2 + 4 = 130;
    //   dist II 2 (one bank): 127 x 2 + 7 = 261; scan II 3 (20.88 ns over 7.3): per k
    //   (t-1) x 3 + 5, sum 3 x (2024-16) + 80 = 6104; select 32 + 6104 + 1 = 6137; emit 17;
    //   group 256 x (3 + 261 + 6137 + 17) + 1 = 1643009. Sum 1644695.
    CHECK(written(c, 512, 4, kVitis) == 1644695);
    c.N = 64;
    c.G = 16;
    c.S = 4;
    c.PEs = 2;
    // read 32 x 2 + 1 = 65; init 33; shuffle 32 x (20 + ceil((2 x 2.33 + 12) / 8.75) = 2) + 1 = 705;
    // sample 8 x (1 + 1) + 1 = 17; dist 32 x (1 + 4 + 1) + 1 = 193; scan sum_k ceil((64-k)/2) =
    // 126 trips x (1 + ceil(10.44/8.75) = 2 -> 3) + 4 = 382; select 8 + 382 + 1 = 391; emit 2 x 3
    // + 1 = 7; group 16 x (3 + 193 + 391 + 7) + 1 = 9505. Sum 10325.
    // Ideal: 64 + 127 + 16 x (32 + 126 + 4) + 4 = 2787.
    CHECK(written(c, 64, 4) == 10325);
    CHECK(ideal(c, 64, 4) == 2787);
}

TEST_CASE("schedules by hand: the simulator's own stages (one PIPELINE II=1 loop)", "[timing][schedule]") {
    graph::SplitConfig sp;
    sp.channels = 3;
    sp.lanes = 3;  // 512 x 1 word: 511 + 1 = 512; ideal 512 + 1
    CHECK(written(sp, 512, 1) == 512);
    CHECK(ideal(sp, 512, 1) == 513);
    sp.channels = 64;
    sp.lanes = 8;  // 10 x 8 = 80
    CHECK(written(sp, 10, 1) == 80);
    CHECK(ideal(sp, 10, 1) == 81);

    kernels::AddConfig ad;
    ad.channels = 64;
    ad.simd = 8;  // 10 x 8 = 80 (add 2.33 ns: 1 cycle); ideal 80 + 2
    CHECK(written(ad, 10, 2) == 80);
    CHECK(ideal(ad, 10, 2) == 82);
    ad.channels = 16;
    ad.simd = 16;
    CHECK(written(ad, 7, 2) == 7);
    CHECK(ideal(ad, 7, 2) == 9);

    kernels::DwcConfig dw;
    dw.channels = 64;
    dw.in_lanes = 4;
    dw.out_lanes = 8;  // max(16, 8) = 16 a pixel: 160
    CHECK(written(dw, 10, 1) == 160);
    CHECK(ideal(dw, 10, 1) == 161);
    dw.channels = 32;
    dw.in_lanes = 32;
    dw.out_lanes = 1;  // 3 x 32 = 96
    CHECK(written(dw, 3, 1) == 96);
    CHECK(ideal(dw, 3, 1) == 97);

    kernels::LabelSelectConfig ls;
    ls.num_classes = 40;
    ls.pe = 1;  // 40 words, the running max 5.01 ns: II 1: 39 + 1 = 40; ideal 40 + 2
    CHECK(written(ls, 1, 2) == 40);
    CHECK(ideal(ls, 1, 2) == 42);
    ls.pe = 4;  // 10 words; 4 compare/selects 20.04 ns in the carried chain: II 3; 9 x 3 + 3 = 30
    CHECK(written(ls, 1, 2) == 30);
    CHECK(ideal(ls, 1, 2) == 12);
}

TEST_CASE("schedules: the as-written loop rows of the grouper are the hand-derived ones", "[timing][schedule]") {
    kernels::GrouperConfig c;
    c.N = 512;
    c.G = 256;
    c.S = 16;
    c.PEs = 4;
    const auto f = timing::latency_model("grouper").schedule(node(c, 512, 4, graph::ScheduleSource::AsWritten));
    CHECK(f.cycles_ideal == 556547);
    const auto& scan = f.loops.loop("scan");
    CHECK(scan.hls_name == "Loop 5.2.1");
    CHECK_FALSE(scan.pipelined);
    CHECK(scan.iteration_latency == 5);
    CHECK(scan.entries == 256 * 16);
    CHECK(scan.cycles == 256 * (5 * 2024 + 16));
    CHECK(scan.cycles_ideal == 256 * 2024);
    CHECK(scan.pipeline_ii == 3);  // what PIPELINE would reach: the compare/select chain
    const auto& dist = f.loops.loop("dist");
    CHECK(dist.pipeline_ii == 2);
    CHECK_THAT(dist.port_bound, Catch::Contains("dists") && Catch::Contains("block"));
    // Under Vitis HLS the unlabeled loops carry its names.
    const auto v = timing::latency_model("grouper").schedule(node(c, 512, 4, graph::ScheduleSource::AsWritten, kVitis));
    CHECK(v.loops.loop("scan").hls_name == "VITIS_LOOP_361_8");
    CHECK(v.loops.loop("scan").pipelined);
    CHECK(v.loops.loop("scan").ii == 3);
}
