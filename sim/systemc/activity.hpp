// What a module is doing, accounted in cycles: busy, stalled on input, stalled on output,
// idle (waiting for a frame's first token, or finished). The FIFO channels set the stall
// states while a module waits on them, so a deadlock can be explained afterwards.
#pragma once

#include <systemc>

#include <array>
#include <cstdint>
#include <string>

#include "systemc/sim_result.hpp"
#include "trace/vcd_writer.hpp"

namespace hls4pc::systemc {

class FifoChannel;

// 1 cycle = 1 ns = 1000 units of SystemC's default resolution (1 ps). cycles() builds the
// time from its integer value: the same time as sc_time(n, SC_NS), without the double
// arithmetic and resolution lookup of that constructor (a wait every step).
inline std::uint64_t now_cycles() { return (std::uint64_t)sc_core::sc_time_stamp().value() / 1000; }
inline sc_core::sc_time cycles(std::uint64_t n) { return sc_core::sc_time::from_value((sc_dt::uint64)n * 1000); }

class Activity {
public:
    explicit Activity(std::string name) : name_(std::move(name)) {}
    void set(StageState s, const FifoChannel* on = nullptr) {
        const std::uint64_t t = now_cycles();
        totals_[(int)state_] += t - since_;
        since_ = t;
        state_ = s;
        waiting_on_ = on;
        if (vcd_) vcd_->change(t, vcd_var_, (std::uint64_t)s);
    }
    void close() { set(StageState::Done); }
    StageState state() const { return state_; }
    const FifoChannel* waiting_on() const { return waiting_on_; }
    std::uint64_t total(StageState s) const { return totals_[(int)s]; }
    std::uint64_t since() const { return since_; }
    const std::string& name() const { return name_; }
    void trace(trace::VcdWriter* vcd, int var) {
        vcd_ = vcd;
        vcd_var_ = var;
    }

private:
    std::string name_;
    StageState state_ = StageState::Idle;
    std::uint64_t since_ = 0;
    std::array<std::uint64_t, 5> totals_{};
    const FifoChannel* waiting_on_ = nullptr;
    trace::VcdWriter* vcd_ = nullptr;
    int vcd_var_ = -1;
};

}  // namespace hls4pc::systemc
