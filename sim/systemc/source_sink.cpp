#include "systemc/source_sink.hpp"

namespace hls4pc::systemc {

SourceModule::SourceModule(const sc_core::sc_module_name& name, timing::FrameSchedule schedule, FifoChannel* out,
                           const std::vector<kernels::Frame>* clouds, std::uint64_t frames,
                           std::vector<FrameTiming>* timing)
    : sc_core::sc_module(name),
      schedule_(std::move(schedule)),
      out_(out),
      clouds_(clouds),
      frames_(frames),
      timing_(timing),
      activity_(std::string(name)) {
    SC_THREAD(run);
}

void SourceModule::run() {
    for (std::uint64_t f = 0; f < frames_; ++f) {
        const kernels::Frame* cloud = clouds_ && !clouds_->empty() ? &(*clouds_)[f] : nullptr;
        std::size_t next_value = 0;
        bool first = true;
        for (const auto& ph : schedule_.phases)
            for (std::uint64_t r = 0; r < ph.repeat; ++r)
                for (const auto& s : ph.body)
                    for (std::uint64_t c = 0; c < s.count; ++c) {
                        activity_.set(StageState::Busy);
                        sc_core::wait(cycles(s.cycles));
                        if (cloud) {
                            out_->write((std::uint32_t)f, cloud->data() + next_value, 3, activity_);
                            next_value += 3;
                        } else {
                            out_->write((std::uint32_t)f, nullptr, 0, activity_);
                        }
                        if (first) (*timing_)[f].first_in = now_cycles();
                        first = false;
                    }
    }
    activity_.close();
}

SinkModule::SinkModule(const sc_core::sc_module_name& name, FifoChannel* in, std::uint64_t tokens_per_frame,
                       std::uint64_t frames, std::vector<FrameTiming>* timing)
    : sc_core::sc_module(name),
      in_(in),
      tokens_per_frame_(tokens_per_frame),
      frames_(frames),
      timing_(timing),
      activity_(std::string(name)) {
    SC_THREAD(run);
}

void SinkModule::run() {
    for (std::uint64_t f = 0; f < frames_; ++f) {
        kernels::Frame first;
        for (std::uint64_t i = 0; i < tokens_per_frame_; ++i) {
            in_->read(activity_, StageState::Idle, i == 0 ? &first : nullptr);
            if (i == 0 && !first.empty()) (*timing_)[f].predicted = first[0];
        }
        (*timing_)[f].last_out = now_cycles();
        ++frames_done_;
    }
    activity_.close();
}

}  // namespace hls4pc::systemc
