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
      kernel_(std::move(kernel)),
      in_(std::move(inputs)),
      out_(std::move(outputs)),
      frames_(frames),
      activity_(name),
      per_frame_(frames) {
    SC_THREAD(run);
}

functional::StageCounters StageModule::counters() const {
    functional::StageCounters all;
    for (const auto& c : per_frame_) all.add(c);
    return all;
}

void StageModule::run() {
    for (std::uint64_t f = 0; f < frames_; ++f) {
        bool first_read = true, first_write = true;
        for (const auto& ph : schedule_.phases)
            for (std::uint64_t r = 0; r < ph.repeat; ++r)
                for (const auto& s : ph.body)
                    for (std::uint64_t c = 0; c < s.count; ++c) do_step(s, (std::uint32_t)f, first_read, first_write);
        for (std::size_t p = 0; p < 2; ++p)
            if (outbox_pos_[p] < outbox_[p].size() || !pending_[p].empty())
                throw std::logic_error(activity_.name() + ": frame " + std::to_string(f) +
                                       " ended with unsent outputs or unused inputs (latency model and kernel disagree)");
        ++frames_done_;
        activity_.set(StageState::Idle);
    }
    activity_.close();
}

void StageModule::do_step(const timing::Step& s, std::uint32_t frame, bool& first_read, bool& first_write) {
    for (std::size_t p = 0; p < in_.size(); ++p)
        for (std::uint32_t j = 0; j < s.reads[p]; ++j) {
            in_[p].fifo->read(activity_, first_read ? StageState::Idle : StageState::StallIn,
                              kernel_ ? &pending_[p] : nullptr);
            first_read = false;
            ++tokens_in_;
        }
    if (s.cycles) {
        activity_.set(StageState::Busy);
        sc_core::wait(cycles(s.cycles));
    }
    const bool writes = s.writes[0] || s.writes[1];
    if (!writes) return;
    if (kernel_ && (!pending_[0].empty() || !pending_[1].empty())) {
        std::array<const kernels::Frame*, 2> in{nullptr, nullptr};
        for (std::size_t p = 0; p < in_.size(); ++p) in[p] = &pending_[p];
        kernel_->run(in, kernel_out_, per_frame_[frame]);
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
    if (first_write) {
        first_write = false;
        if (schedule_.fill_cycles) {
            activity_.set(StageState::Busy);
            sc_core::wait(cycles(schedule_.fill_cycles));
        }
    }
    for (std::size_t p = 0; p < out_.size(); ++p)
        for (std::uint32_t j = 0; j < s.writes[p]; ++j) {
            ++tokens_out_;
            if (!out_[p].fifo) continue;
            if (!kernel_) {
                out_[p].fifo->write(frame, nullptr, 0, activity_);
                continue;
            }
            const std::size_t v = (std::size_t)out_[p].values_per_token;
            if (outbox_pos_[p] + v > outbox_[p].size())
                throw std::logic_error(activity_.name() + ": the latency model writes a token the kernel did not produce");
            // (write() copies the values before it returns; the outbox is not touched while
            // this process waits in it.)
            out_[p].fifo->write(frame, outbox_[p].data() + outbox_pos_[p], v, activity_);
            outbox_pos_[p] += v;
        }
}

}  // namespace hls4pc::systemc
