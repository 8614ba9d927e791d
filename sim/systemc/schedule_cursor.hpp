// A position in a frame's schedule (phase, repeat, step of the body, count of that step):
// the modules are SC_METHODs that return whenever they wait, so the loops over the
// schedule are kept as a position that survives the return. It visits the same steps in
// the same order as the nested loops phases x repeat x body x count.
#pragma once

#include <cstddef>
#include <cstdint>

#include "timing/latency_model.hpp"

namespace hls4pc::systemc {

class ScheduleCursor {
public:
    explicit ScheduleCursor(const timing::FrameSchedule& s) : s_(&s) { settle(); }
    bool done() const { return phase_ == s_->phases.size(); }  // the frame's steps are all played
    const timing::Step& step() const { return s_->phases[phase_].body[step_]; }
    void next() {
        ++count_;
        settle();
    }
    void restart() {  // the next frame
        phase_ = step_ = 0;
        repeat_ = count_ = 0;
        settle();
    }

private:
    // Moves on to the first existing step at or after the position (skipping steps of count
    // 0, empty bodies, phases repeated 0 times), or to done().
    void settle() {
        while (phase_ < s_->phases.size()) {
            const timing::Phase& ph = s_->phases[phase_];
            if (repeat_ < ph.repeat) {
                if (step_ < ph.body.size()) {
                    if (count_ < ph.body[step_].count) return;
                    ++step_;
                    count_ = 0;
                    continue;
                }
                ++repeat_;
                step_ = 0;
                count_ = 0;
                continue;
            }
            ++phase_;
            repeat_ = count_ = 0;
            step_ = 0;
        }
    }
    const timing::FrameSchedule* s_;
    std::size_t phase_ = 0, step_ = 0;
    std::uint64_t repeat_ = 0, count_ = 0;
};

}  // namespace hls4pc::systemc
