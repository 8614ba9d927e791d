// The latency model of each stage kind, one file each (timing/<kind>.cpp); each kind's
// descriptor (sim/stages/<kind>.cpp) holds its model.
#pragma once

#include <memory>

#include "timing/latency_model.hpp"

namespace hls4pc::timing {

std::unique_ptr<LatencyModel> make_split_latency();
std::unique_ptr<LatencyModel> make_mvau_latency();
std::unique_ptr<LatencyModel> make_relu_latency();
std::unique_ptr<LatencyModel> make_requant_latency();
std::unique_ptr<LatencyModel> make_maxpool_latency();
std::unique_ptr<LatencyModel> make_add_latency();
std::unique_ptr<LatencyModel> make_dwc_latency();
std::unique_ptr<LatencyModel> make_grouper_latency();
std::unique_ptr<LatencyModel> make_label_select_latency();

// The frame's remaining cycles: the ideal frame pays latency.depth once; a timed frame pays
// what its loops take beyond its steps (depths, loop entry and exit).
void finish_frame(FrameSchedule& f, const LoopSchedule& loops, bool ideal, const graph::StageNode& n);
// `schedule: report`: the module's reported (or measured) cycles a frame, over its loops'.
// `loops_from_report`: some loop of the stage took the report's numbers (else a total below
// the model's loops replaces them: the report is the only figure of the module).
void apply_report_total(FrameSchedule& f, const graph::ReportedSchedule& r, bool loops_from_report = true);

// A loop's cycles a frame in the column asked for.
inline std::uint64_t column(const LoopSchedule& s, const std::string& loop, bool ideal) {
    const LoopTiming& t = s.loop(loop);
    return ideal ? t.cycles_ideal : t.cycles;
}

// Cycles an iteration of a one-loop stage takes: the ideal II, else the achieved II (or an
// unpipelined iteration's latency).
std::uint64_t cycles_per_iteration(const LoopTiming& t, bool ideal, std::uint64_t ideal_ii);

// `tokens` steps reading/writing one token each on the given ports, `cycles` in all: the
// cycles spread evenly, the remainder in a step without I/O after them.
void spread(std::vector<Step>& body, std::uint64_t tokens, std::uint64_t cycles, std::array<std::uint32_t, kMaxPorts> reads,
            std::array<std::uint32_t, kMaxPorts> writes);

// A one-loop stage (`loop`: pixels x words iterations): every pixel reads one token on
// `inputs` ports and writes one on `outputs` ports, words x (cycles an iteration) each.
FrameSchedule one_loop_frame(const graph::StageNode& n, const LoopSchedule& s, const std::string& loop,
                             std::uint64_t words, int inputs, int outputs, bool ideal, std::uint64_t ideal_ii);
// A loop as a kernel writes it: names, source line and text, trips a entry and section 8's
// iterations (one value, or one per parent iteration); pragmas and accesses set after.
LoopSpec loop_spec(const std::string& name, const std::string& hls_name, int line, const std::string& code,
                   std::vector<std::uint64_t> trips, std::vector<std::uint64_t> ideal_trips);
int log2_ceil(std::uint64_t v);  // levels of a v:1 mux; 0 for v <= 1

// Its loop: PIPELINE II=1 over pixels x words (the simulator's own stages, FINN's style).
LoopSpec pipelined_loop(const std::string& name, const std::string& hls_name, const std::string& code,
                        std::uint64_t trips, std::vector<std::pair<std::string, std::uint32_t>> streams,
                        std::vector<Op> body);

// The schedule of a stage that handles one pixel a step: read one token on each of
// `inputs` ports, `cycles` busy, write one token on each of `outputs` ports.
FrameSchedule pixelwise_schedule(std::uint64_t pixels, std::uint64_t cycles, int inputs, int outputs,
                                 std::uint64_t fill);

}  // namespace hls4pc::timing
