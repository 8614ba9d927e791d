// The latency model of each stage kind, one file each (timing/<kind>.cpp); each kind's
// descriptor (sim/stages/<kind>.cpp) holds its model.
#pragma once

#include <memory>

#include "timing/latency_model.hpp"

namespace hls4pc::timing {

std::unique_ptr<LatencyModel> make_split_latency();
std::unique_ptr<LatencyModel> make_mvau_latency();
std::unique_ptr<LatencyModel> make_relu_latency();
std::unique_ptr<LatencyModel> make_maxpool_latency();
std::unique_ptr<LatencyModel> make_add_latency();
std::unique_ptr<LatencyModel> make_dwc_latency();
std::unique_ptr<LatencyModel> make_grouper_latency();
std::unique_ptr<LatencyModel> make_label_select_latency();

// The schedule of a stage that handles one pixel a step: read one token on each of
// `inputs` ports, `cycles` busy, write one token on each of `outputs` ports.
FrameSchedule pixelwise_schedule(std::uint64_t pixels, std::uint64_t cycles, int inputs, int outputs,
                                 std::uint64_t fill);

}  // namespace hls4pc::timing
