#include "systemc/stage_module.hpp"

#include <stdexcept>

namespace hls4pc::systemc {

std::string systemc_name(std::string s) {
    for (char& c : s)
        if (c == '.' || c == ':' || c == ' ') c = '_';
    return s;
}

StageModule::StageModule(const sc_core::sc_module_name& sc_name, const std::string& name,
                         timing::FrameSchedule schedule,
                         std::unique_ptr<functional::StageKernel> kernel, std::vector<PortBinding> inputs,
                         std::vector<PortBinding> outputs, std::uint64_t frames)
    : sc_core::sc_module(sc_name),
      schedule_(std::move(schedule)),
      at_(schedule_),
      kernel_(std::move(kernel)),
      in_(std::move(inputs)),
      out_(std::move(outputs)),
      frames_(frames),
      activity_(name),
      per_frame_(frames) {
    SC_METHOD(resume);
}

functional::StageCounters StageModule::counters() const {
    functional::StageCounters all;
    for (const auto& c : per_frame_) all.add(c);
    return all;
}

// Each return inside the loop has set what the process waits for; it is called again then
// and goes on from doing_/port_/token_. Leaving the loop (all frames done) sets nothing:
// the process is not called again.
void StageModule::resume() {
    while (frame_ < frames_) {
        if (at_.done()) {
            end_frame();
            continue;
        }
        const timing::Step& s = at_.step();
        switch (doing_) {
        case Doing::Reads:
            for (; port_ < in_.size(); ++port_, token_ = 0)
                for (; token_ < s.reads[port_]; ++token_) {
                    if (!in_[port_].fifo->try_read(activity_, first_read_ ? StageState::Idle : StageState::StallIn,
                                                   kernel_ ? &pending_[port_] : nullptr))
                        return;
                    first_read_ = false;
                    start_frame();
                    ++tokens_in_;
                }
            doing_ = Doing::Busy;
            start_frame();
            if (s.cycles) {
                activity_.set(StageState::Busy);
                sc_core::next_trigger(cycles(s.cycles));
                return;
            }
            [[fallthrough]];
        case Doing::Busy:
            doing_ = Doing::Writes;
            port_ = 0;
            token_ = 0;
            if (s.writes[0] || s.writes[1]) {
                compute();
                if (first_write_) {
                    first_write_ = false;
                    if (schedule_.fill_cycles) {
                        activity_.set(StageState::Busy);
                        sc_core::next_trigger(cycles(schedule_.fill_cycles));
                        return;
                    }
                }
            }
            [[fallthrough]];
        case Doing::Writes:
            for (; port_ < out_.size(); ++port_, token_ = 0)
                for (; token_ < s.writes[port_]; ++token_)
                    if (!write_token(port_)) return;
            doing_ = Doing::Reads;
            port_ = 0;
            token_ = 0;
            at_.next();
        }
    }
    activity_.close();
}

void StageModule::compute() {
    if (!kernel_ || (pending_[0].empty() && pending_[1].empty())) return;
    // The pending values are read by nobody after the call (the FIFO's tap keeps its own
    // copy): the kernel may consume them, as in the functional pipeline (run_owned: split
    // and DWC move their input instead of copying it, and the DWC leaves the raw check to
    // its consumer, which checks its inputs itself).
    kernel_->run_owned(pending_, kernel_out_, per_frame_[frame_]);
    for (std::size_t p = 0; p < out_.size(); ++p) {
        if (!out_[p].fifo) continue;
        auto& box = outbox_[p];
        if (outbox_pos_[p] == box.size()) {  // all sent: take the new values whole
            box.swap(kernel_out_[p]);
            outbox_pos_[p] = 0;
        } else {
            box.insert(box.end(), kernel_out_[p].begin(), kernel_out_[p].end());
        }
    }
    for (auto& pend : pending_) pend.clear();
}

bool StageModule::write_token(std::size_t p) {
    if (FifoChannel* fifo = out_[p].fifo) {
        if (!kernel_) {
            if (!fifo->try_write((std::uint32_t)frame_, nullptr, 0, activity_)) return false;
        } else {
            auto& box = outbox_[p];
            const std::size_t v = (std::size_t)out_[p].values_per_token;
            if (outbox_pos_[p] + v > box.size())
                throw std::logic_error(activity_.name() + ": the latency model writes a token the kernel did not produce");
            if (outbox_pos_[p] == 0 && box.size() == v) {  // the token is the whole outbox: hand it on
                if (!fifo->try_write((std::uint32_t)frame_, box, activity_)) return false;
            } else {
                if (!fifo->try_write((std::uint32_t)frame_, box.data() + outbox_pos_[p], v, activity_)) return false;
                outbox_pos_[p] += v;
            }
        }
    }
    ++tokens_out_;
    return true;
}

void StageModule::start_frame() {
    if (started_) return;
    started_ = true;
    spans_.push_back(FrameSpan{now_cycles(), 0});
}

void StageModule::end_frame() {
    for (std::size_t p = 0; p < 2; ++p)
        if (outbox_pos_[p] < outbox_[p].size() || !pending_[p].empty())
            throw std::logic_error(activity_.name() + ": frame " + std::to_string(frame_) +
                                   " ended with unsent outputs or unused inputs (latency model and kernel disagree)");
    ++frames_done_;
    start_frame();  // a frame of no steps at all still gets its (empty) span
    spans_.back().end = now_cycles();
    started_ = false;
    activity_.set(StageState::Idle);
    ++frame_;
    first_read_ = first_write_ = true;
    at_.restart();
}

}  // namespace hls4pc::systemc
