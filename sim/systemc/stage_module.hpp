// One dataflow stage as a SystemC module: it plays its latency model's schedule frame by
// frame (read tokens, be busy the step's cycles, write tokens; the pipeline depth once a
// frame before the first write) and computes with the stage's kernel — the same kernel as
// the functional path — on the pixels read since its last output.
//
// The process is an SC_METHOD, not an SC_THREAD: each call carries on from where the last
// one stopped until it has to wait, names what it waits for (next_trigger) and returns.
// A thread would cost a coroutine stack to map, switch to and unmap for every stage; a
// method makes the same waits in the same order, and SystemC queues triggered methods
// exactly as it queues threads, so every process runs at the same times and in the same
// order within a time: cycles and FIFO occupancies are unchanged. (All of the pipeline's
// processes are methods: SystemC runs a delta's methods before its threads, so a mix
// would reorder them.)
#pragma once

#include <systemc>

#include <array>
#include <memory>
#include <vector>

#include "functional/stage_kernel.hpp"
#include "systemc/activity.hpp"
#include "systemc/fifo_channel.hpp"
#include "systemc/schedule_cursor.hpp"
#include "timing/latency_model.hpp"

namespace hls4pc::systemc {

struct PortBinding {
    FifoChannel* fifo = nullptr;  // nullptr: an output nobody reads (discarded)
    int values_per_token = 0;
};

std::string systemc_name(std::string graph_name);

class StageModule : public sc_core::sc_module {
public:
    SC_HAS_PROCESS(StageModule);
    // kernel nullptr = timing only (tokens carry no values).
    // `name`: the graph's stage name; `sc_name`: the same with '_' for the dots SystemC refuses
    // (systemc_name()); it must be built by the caller, as SystemC's naming stack requires.
    StageModule(const sc_core::sc_module_name& sc_name, const std::string& name, timing::FrameSchedule schedule,
                std::unique_ptr<functional::StageKernel> kernel, std::vector<PortBinding> inputs,
                std::vector<PortBinding> outputs, std::uint64_t frames);

    Activity& activity() { return activity_; }
    functional::StageCounters counters() const;  // all frames
    const functional::StageCounters& frame_counters(std::uint64_t f) const { return per_frame_[f]; }
    std::uint64_t frames_done() const { return frames_done_; }
    std::uint64_t tokens_in() const { return tokens_in_; }
    std::uint64_t tokens_out() const { return tokens_out_; }
    const timing::FrameSchedule& schedule() const { return schedule_; }
    const std::vector<FrameSpan>& frame_spans() const { return spans_; }
    std::unique_ptr<functional::StageKernel> release_kernel() { return std::move(kernel_); }  // after the run

private:
    void resume();                  // the SC_METHOD
    void compute();                 // the kernel on the pixels read since the last write
    bool write_token(std::size_t p);  // false: waits for room
    void end_frame();
    void start_frame();  // the span's start, once a frame

    timing::FrameSchedule schedule_;
    ScheduleCursor at_;
    // Where the current step stands: reading (port_, token_), busy, or writing (port_, token_).
    enum class Doing { Reads, Busy, Writes } doing_ = Doing::Reads;
    std::size_t port_ = 0;
    std::uint32_t token_ = 0;
    std::uint64_t frame_ = 0;
    bool first_read_ = true, first_write_ = true;  // of the frame
    bool started_ = false;                          // the frame's span has its start
    std::unique_ptr<functional::StageKernel> kernel_;
    std::vector<PortBinding> in_, out_;
    std::uint64_t frames_;
    Activity activity_;
    std::vector<functional::StageCounters> per_frame_;
    std::vector<FrameSpan> spans_;
    std::array<kernels::Frame, 2> pending_;      // values read since the last kernel call
    // Values computed, not yet written: outbox_[p] from outbox_pos_[p] on (whole tokens).
    std::array<kernels::Frame, 2> outbox_;
    std::array<std::size_t, 2> outbox_pos_{};
    std::array<kernels::Frame, 2> kernel_out_;   // the kernel's output buffers (reused)
    std::uint64_t frames_done_ = 0, tokens_in_ = 0, tokens_out_ = 0;
};

}  // namespace hls4pc::systemc
