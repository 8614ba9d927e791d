// A graph::StreamSink that keeps what a run hands it, and how: each (frame, channel) once,
// a channel's frames in order, and the simulated time of each hand-over.
#pragma once

#include <systemc>

#include <cstdint>
#include <string>
#include <vector>

#include "graph/stream_sink.hpp"

namespace testsupport {

class StreamCollector final : public hls4pc::graph::StreamSink {
public:
    StreamCollector(std::size_t frames, std::size_t channels)
        : streams(frames, std::vector<hls4pc::kernels::Frame>(channels)),
          handed_at_ns(frames, std::vector<double>(channels, -1)),
          next_frame_(channels, 0) {}
    void stream_done(std::uint64_t frame, std::size_t channel, hls4pc::kernels::Frame&& values) noexcept override {
        if (frame >= streams.size() || channel >= next_frame_.size()) {
            misuse.push_back("frame " + std::to_string(frame) + " channel " + std::to_string(channel) + ": out of range");
            return;
        }
        if (frame != next_frame_[channel])
            misuse.push_back("channel " + std::to_string(channel) + ": frame " + std::to_string(frame) + " came, " +
                             std::to_string(next_frame_[channel]) + " was next");
        next_frame_[channel] = frame + 1;
        streams[frame][channel] = std::move(values);
        handed_at_ns[frame][channel] = sc_core::sc_time_stamp().to_seconds() * 1e9;
        ++calls;
    }

    std::vector<std::vector<hls4pc::kernels::Frame>> streams;  // [frame][channel]
    std::vector<std::vector<double>> handed_at_ns;              // when (-1: never)
    std::vector<std::string> misuse;                            // out of order, twice, out of range
    std::size_t calls = 0;

private:
    std::vector<std::uint64_t> next_frame_;
};

}  // namespace testsupport
