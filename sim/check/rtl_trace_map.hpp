// Which signals of an RTL trace carry which stream of a dump directory (crosscheck
// --rtl-vcd, docs/crosscheck.md "RTL traces"). YAML:
//   clock: tb.clk                     # full hierarchical name, dots between scopes
//   reset: tb.rst                     # optional: edges while it is active carry nothing
//   reset_active: high                # optional: high (default) or low
//   streams:
//     - name: 005_embed.relu_out0     # the stream's file stem in the expected dump dir
//       tdata: tb.dut.out_tdata       # at least the stream's word bits; bits above are padding
//       tvalid: tb.dut.out_tvalid
//       tready: tb.dut.out_tready     # optional: absent = always ready
//       tlast: tb.dut.out_tlast       # optional: checked on each frame's last word
// An ap_fifo port (HLS dataflow channels: _din, _write, _full_n) is the same handshake:
// tdata = din, tvalid = write, tready = full_n.
#pragma once

#include <string>
#include <vector>

namespace hls4pc::check {

struct RtlStreamSignals {
    std::string name;  // stream file stem ("005_embed.relu_out0")
    std::string tdata, tvalid, tready, tlast;  // tready/tlast may be empty
    std::string where;  // "MAP: field streams[2]" for errors
};

struct RtlTraceMap {
    std::string file;
    std::string clock, clock_where;
    std::string reset, reset_where;
    bool reset_active_high = true;
    std::vector<RtlStreamSignals> streams;
};

// Throws InputError naming the file and field (a missing key, an unknown key, a stream
// named twice).
RtlTraceMap read_rtl_trace_map(const std::string& path);

// The map's YAML text (export-hls --project writes one for its top).
std::string rtl_trace_map_text(const RtlTraceMap& m, const std::string& comment);

}  // namespace hls4pc::check
