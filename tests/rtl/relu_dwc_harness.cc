// Verilator harness for relu_dwc_top (relu_dwc_top.v): feeds a hex dump of the ReLU's input
// stream (one frame or several, fed in turn, again from the first when --frames asks more), traces the whole hierarchy to a VCD and prints, per frame, the edges of the first
// and last transaction of each stream (in, relu, out).
//
//   relu_dwc_harness --in IN.hex --vcd OUT.vcd [--frames N] [--words-per-frame W]
//                    [--seed S] [--in-stall P] [--out-stall P] [--gap G]
//
// Clock: period 10 time units, clk high at t = 0 (not an edge), falling edges at t = 5, 15,
// ..., rising edges at t = 10, 20, ...; the VCD is dumped at every half cycle. rst is high for the first 4 rising edges; edge 0 is the first
// rising edge at which rst is sampled low, at t = 10 * (edge + 5). The harness changes its
// inputs (rst, in_tvalid, in_tdata, out_tready) only at the falling edge (start of the low
// half), so they are stable at the next rising edge. A transaction = tvalid && tready as
// sampled just before a rising edge.
//
// Stdout, one line per frame (nothing else):
//   frame=F in_first=E in_last=E relu_first=E relu_last=E out_first=E out_last=E
// Errors go to stderr, exit 1 (2 for bad usage).
//
// Built by build.sh (verilator --cc --exe --build --trace). Named .cc, not .cpp, so that
// tests/CMakeLists.txt's GLOB_RECURSE of tests/*.cpp does not take it into hls4pc-tests.
#include "Vrelu_dwc_top.h"
#include "verilated.h"
#include "verilated_vcd_c.h"

#include <cctype>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <memory>
#include <random>
#include <string>
#include <vector>

namespace {

[[noreturn]] void fail(const std::string& msg, int rc = 1) {
  std::fprintf(stderr, "relu_dwc_harness: %s\n", msg.c_str());
  std::exit(rc);
}

void usage() {
  std::fprintf(stderr,
               "usage: relu_dwc_harness --in IN.hex --vcd OUT.vcd [--frames N] "
               "[--words-per-frame W] [--seed S] [--in-stall P] [--out-stall P] [--gap G]\n");
  std::exit(2);
}

std::vector<uint16_t> read_hex(const std::string& path) {
  std::ifstream f(path);
  if (!f) fail("cannot open " + path);
  std::vector<uint16_t> words;
  std::string line;
  size_t lineno = 0;
  while (std::getline(f, line)) {
    ++lineno;
    size_t b = 0, e = line.size();
    while (b < e && std::isspace(static_cast<unsigned char>(line[b]))) ++b;
    while (e > b && std::isspace(static_cast<unsigned char>(line[e - 1]))) --e;
    if (b == e) continue;  // blank line
    std::string s = line.substr(b, e - b);
    if (s.size() > 2 && s[0] == '0' && (s[1] == 'x' || s[1] == 'X')) s = s.substr(2);
    if (s.empty() || s.size() > 4) fail(path + ":" + std::to_string(lineno) + ": not a 16-bit hex word");
    unsigned v = 0;
    for (char c : s) {
      if (!std::isxdigit(static_cast<unsigned char>(c)))
        fail(path + ":" + std::to_string(lineno) + ": not a 16-bit hex word");
      v = v * 16 + static_cast<unsigned>(std::isdigit(static_cast<unsigned char>(c))
                                             ? c - '0'
                                             : std::tolower(static_cast<unsigned char>(c)) - 'a' + 10);
    }
    words.push_back(static_cast<uint16_t>(v));
  }
  return words;
}

struct Span {
  long long first = -1, last = -1;
  void hit(long long edge) {
    if (first < 0) first = edge;
    last = edge;
  }
};

}  // namespace

int main(int argc, char** argv) {
  std::string in_path, vcd_path;
  long long frames = 1, words_per_frame = 8192, gap = 0;
  unsigned long long seed = 1;
  double in_stall = 0.0, out_stall = 0.0;
  for (int i = 1; i < argc; ++i) {
    std::string a = argv[i];
    if (i + 1 >= argc) usage();
    std::string v = argv[++i];
    char* end = nullptr;
    auto num = [&](long long lo) {
      long long x = std::strtoll(v.c_str(), &end, 10);
      if (v.empty() || *end || x < lo) fail("bad value for " + a + ": " + v, 2);
      return x;
    };
    auto prob = [&]() {
      double x = std::strtod(v.c_str(), &end);
      if (v.empty() || *end || !(x >= 0.0 && x < 1.0)) fail("bad probability for " + a + ": " + v, 2);
      return x;
    };
    if (a == "--in") in_path = v;
    else if (a == "--vcd") vcd_path = v;
    else if (a == "--frames") frames = num(1);
    else if (a == "--words-per-frame") words_per_frame = num(16);
    else if (a == "--seed") {
      seed = std::strtoull(v.c_str(), &end, 10);
      if (v.empty() || *end) fail("bad value for --seed: " + v, 2);
    } else if (a == "--in-stall") in_stall = prob();
    else if (a == "--out-stall") out_stall = prob();
    else if (a == "--gap") gap = num(0);
    else usage();
  }
  if (in_path.empty() || vcd_path.empty()) usage();
  if (words_per_frame % 16 != 0) fail("--words-per-frame must be a multiple of 16", 2);

  std::vector<uint16_t> frame_words = read_hex(in_path);
  if (static_cast<long long>(frame_words.size()) < words_per_frame)
    fail(in_path + " has " + std::to_string(frame_words.size()) + " words, fewer than " +
         std::to_string(words_per_frame));
  // A file of k frames (a dump directory's frames, concatenated) feeds them in turn.
  frame_words.resize(frame_words.size() / static_cast<size_t>(words_per_frame) * static_cast<size_t>(words_per_frame));

  const long long total_in = frames * words_per_frame;
  const long long total_out = total_in / 16;
  const long long cycle_limit = 100 * total_in + 1000;
  const int reset_edges = 4;

  auto ctx = std::make_unique<VerilatedContext>();
  ctx->traceEverOn(true);
  auto top = std::make_unique<Vrelu_dwc_top>(ctx.get(), "TOP");
  auto vcd = std::make_unique<VerilatedVcdC>();
  top->trace(vcd.get(), 99);
  vcd->open(vcd_path.c_str());
  if (!vcd->isOpen()) fail("cannot open " + vcd_path);

  std::mt19937_64 rng(seed);
  auto chance = [&](double p) {  // one draw per call, whatever p is: same sequence for any P
    double u = static_cast<double>(rng() >> 11) * (1.0 / 9007199254740992.0);
    return u < p;
  };

  std::vector<Span> in_span(frames), relu_span(frames), out_span(frames);
  long long in_count = 0, relu_count = 0, out_count = 0;
  long long gap_left = 0;

  // t = 0: clk high (no edge), rst high. Each cycle: falling edge at t + 5, where the
  // harness changes its inputs, then rising edge at t + 10.
  uint64_t t = 0;
  top->clk = 1;
  top->rst = 1;
  top->in_tvalid = 0;
  top->in_tdata = 0;
  top->out_tready = 0;
  top->eval();
  vcd->dump(t);

  bool in_fire = false;  // input transaction at the previous rising edge
  // Edge index of the coming rising edge; edges -4..-1 are the reset edges.
  for (long long edge = -reset_edges;; ++edge) {
    if (edge >= cycle_limit) {
      vcd->close();
      fail("cycle limit " + std::to_string(cycle_limit) + " hit: " + std::to_string(out_count) +
           " of " + std::to_string(total_out) + " output words received");
    }
    // Falling edge: the harness's inputs change here, for rising edge `edge`.
    t += 5;
    top->clk = 0;
    top->eval();
    if (edge >= 0) {  // out of reset from edge 0 on
      const bool stall_in = chance(in_stall);
      const bool stall_out = chance(out_stall);
      top->rst = 0;
      if (in_fire && in_count % words_per_frame == 0) gap_left = gap;  // a frame just ended
      if (top->in_tvalid && !in_fire) {
        // AXI-stream: a word offered stays offered (same data) until it is taken.
      } else if (in_count < total_in && gap_left == 0 && !stall_in) {
        top->in_tvalid = 1;
        top->in_tdata = frame_words[static_cast<size_t>(in_count) % frame_words.size()];
      } else {
        if (in_count < total_in && gap_left > 0) --gap_left;
        top->in_tvalid = 0;
      }
      top->out_tready = stall_out ? 0 : 1;
      top->eval();
    }
    vcd->dump(t);

    // Handshakes as sampled just before the rising edge.
    in_fire = top->in_tvalid && top->in_tready;
    const bool relu_fire = top->relu_tvalid && top->relu_tready;
    const bool out_fire = top->out_tvalid && top->out_tready;
    if (edge >= 0) {
      if (in_fire) in_span[in_count++ / words_per_frame].hit(edge);
      if (relu_fire && relu_count < total_in) relu_span[relu_count++ / words_per_frame].hit(edge);
      if (out_fire && out_count < total_out) out_span[out_count++ / (words_per_frame / 16)].hit(edge);
    }

    // Rising edge.
    t += 5;
    top->clk = 1;
    top->eval();
    vcd->dump(t);
    if (out_count == total_out) {
      // One more falling edge, inputs unchanged, so the last high half is in the VCD.
      t += 5;
      top->clk = 0;
      top->eval();
      vcd->dump(t);
      break;
    }
  }
  top->final();
  vcd->close();

  for (long long f = 0; f < frames; ++f)
    std::printf("frame=%lld in_first=%lld in_last=%lld relu_first=%lld relu_last=%lld "
                "out_first=%lld out_last=%lld\n",
                f, in_span[f].first, in_span[f].last, relu_span[f].first, relu_span[f].last,
                out_span[f].first, out_span[f].last);
  return 0;
}
