#include "systemc/source_sink.hpp"

namespace hls4pc::systemc {

SourceModule::SourceModule(const sc_core::sc_module_name& name, timing::FrameSchedule schedule, FifoChannel* out,
                           const std::vector<kernels::Frame>* clouds, std::uint64_t frames,
                           std::vector<FrameTiming>* timing)
    : sc_core::sc_module(name),
      schedule_(std::move(schedule)),
      at_(schedule_),
      out_(out),
      clouds_(clouds),
      frames_(frames),
      timing_(timing),
      activity_(std::string(name)) {
    SC_METHOD(resume);
}

// Each step: busy its cycles (a wait even of 0 cycles: a delta cycle), then one point token.
void SourceModule::resume() {
    while (frame_ < frames_) {
        if (at_.done()) {
            ++frame_;
            next_value_ = written_ = 0;
            at_.restart();
            continue;
        }
        if (!busy_done_) {
            activity_.set(StageState::Busy);
            sc_core::next_trigger(cycles(at_.step().cycles));
            busy_done_ = true;
            return;
        }
        const kernels::Frame* cloud = clouds_ && !clouds_->empty() ? &(*clouds_)[frame_] : nullptr;
        if (cloud) {
            if (!out_->try_write((std::uint32_t)frame_, cloud->data() + next_value_, 3, activity_)) return;
            next_value_ += 3;
        } else if (!out_->try_write((std::uint32_t)frame_, nullptr, 0, activity_)) {
            return;
        }
        if (written_++ == 0) (*timing_)[frame_].first_in = now_cycles();
        busy_done_ = false;
        at_.next();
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
    SC_METHOD(resume);
}

void SinkModule::resume() {
    while (frames_done_ < frames_) {
        if (token_ < tokens_per_frame_) {
            if (!in_->try_read(activity_, StageState::Idle, token_ == 0 ? &first_ : nullptr)) return;
            if (token_ == 0 && !first_.empty()) (*timing_)[frames_done_].predicted = first_[0];
            ++token_;
            continue;
        }
        (*timing_)[frames_done_].last_out = now_cycles();
        ++frames_done_;
        token_ = 0;
        first_.clear();
    }
    activity_.close();
}

}  // namespace hls4pc::systemc
