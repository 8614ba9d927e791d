#include "export/hls_project.hpp"

#include <algorithm>
#include <sstream>

#include "check/dump_directory.hpp"
#include "check/library_compat.hpp"
#include "check/rtl_trace_map.hpp"
#include "graph/schedule.hpp"
#include "export/hls_export.hpp"
#include "export/hls_project_files.hpp"
#include "export/hls_stage_emitter.hpp"
#include "export/project_files.hpp"
#include "graph/stage_kind.hpp"
#include "util/atomic_file.hpp"
#include "util/error.hpp"

namespace hls4pc::hls {

namespace {

// The stages the unmodified library cannot build, all of them in one error.
void refuse_inexpressible(const graph::Graph& g) {
    const check::CompatReport r = check::library_compatibility(g);
    std::string why;
    for (const auto& s : r.stages) {
        if (s.level != check::Compat::Inexpressible) continue;
        for (const auto& reason : s.reasons)
            if (reason.level == check::Compat::Inexpressible)
                why += "\n  " + s.stage + ": " + reason.what + (reason.remedy.empty() ? "" : " (" + reason.remedy + ")");
    }
    if (!why.empty())
        throw InputError("export-hls --project: " + std::to_string(r.count(check::Compat::Inexpressible)) +
                         " stage(s) the unmodified HLS4PC library cannot build (docs/library-compat.md):" + why);
}

struct StageCode {
    std::string function;           // "stage_<ident>"
    std::string signature;          // its parameter list
    std::string body;
    std::vector<std::string> headers;
    std::vector<int> out_bits;
    std::vector<std::uint64_t> discarded_words;
};

std::string parameter_list(const StageEmitter& e) {
    std::string p;
    for (std::size_t i = 0; i < e.inputs(); ++i)
        p += (p.empty() ? "" : ", ") + StageEmitter::word_stream(e.in_bits(i)) + "& in" + std::to_string(i);
    for (std::size_t i = 0; i < e.outputs(); ++i)
        p += (p.empty() ? "" : ", ") + StageEmitter::word_stream(e.out_bits(i)) + "& out" + std::to_string(i);
    return p;
}

StageCode emit_stage(const graph::Graph& g, const graph::StageNode& s) {
    const auto& kind = graph::stage_kind_of(s.config);
    std::vector<int> in_bits, out_bits;
    for (int c : s.inputs) in_bits.push_back(g.channels.at((std::size_t)c).width_bits());
    for (int c : s.outputs) out_bits.push_back(c < 0 ? 0 : g.channels.at((std::size_t)c).width_bits());
    StageEmitter e(s.name, c_identifier(s.name), in_bits, out_bits);
    kind.hls_stage(e, s);
    StageCode code;
    code.function = "stage_" + e.ident();
    for (std::size_t p = 0; p < e.outputs(); ++p) {
        if (e.out_bits(p) <= 0)
            throw std::logic_error("hls_stage of " + s.name + ": output " + std::to_string(p) +
                                   " is discarded and its width was not stated");
        code.out_bits.push_back(e.out_bits(p));
        code.discarded_words.push_back(e.discarded_words(p));
    }
    code.signature = parameter_list(e);
    code.body = e.body();
    code.headers = e.weight_headers();
    return code;
}

std::string channel_var(const graph::Graph& g, int channel, const std::vector<int>& index_of) {
    const auto& c = g.channels.at((std::size_t)channel);
    if (c.producer < 0) return "points_in";
    if (c.consumer < 0) return "label_out";
    std::string v = std::to_string(index_of[(std::size_t)channel]);
    v.insert(0, (std::size_t)std::max(0, 3 - (int)v.size()), '0');
    return "s" + v;
}

}  // namespace

namespace {
// crosscheck --rtl-vcd's map for the top's two AXI-stream ports as the vendor's Verilog
// co-simulation testbench names them: apatb_<top>_top instantiates the top as AESL_inst_<top>;
// Vivado HLS 2019.2 calls an hls::stream<ap_uint<N>> port <name>_V_TDATA, Vitis HLS <name>_TDATA.
std::string cosim_trace_map(const graph::Graph& g, const std::vector<check::DumpStream>& streams) {
    const graph::HlsTool tool = g.stages.empty() ? graph::HlsTool::VivadoHls2019_2 : g.stages.front().latency.tool;
    const std::string dut = "apatb_hls4pc_top_top.AESL_inst_hls4pc_top.";
    const std::string v = tool == graph::HlsTool::VivadoHls2019_2 ? "_V" : "";
    check::RtlTraceMap m;
    m.clock = dut + "ap_clk";
    m.reset = dut + "ap_rst_n";
    m.reset_active_high = false;
    for (const auto& s : streams) {
        const bool in = s.kind == "source", out = s.consumer == "output";
        if (!in && !out) continue;
        const std::string port = dut + (in ? "points_in" : "label_out") + v;
        m.streams.push_back({s.file.substr(0, s.file.size() - 4), port + "_TDATA", port + "_TVALID", port + "_TREADY", "", ""});
    }
    return check::rtl_trace_map_text(
        m, std::string("crosscheck --rtl-vcd TRACE.vcd --map cosim_trace_map.yaml --expected-dir <run --dump-dir>:\n") +
               "the top's streams in a trace of `cosim_design -trace_level port` (" + graph::tool_title(tool) +
               " port names;\nthe other tool's differ: Vivado HLS adds _V). Check the names with\n"
               "`grep '\\$var' TRACE.vcd` and edit them if your simulator's differ (docs/crosscheck.md).");
}
}  // namespace

void write_hls_project(StagedDirectory& out, const graph::Graph& g, const timing::Estimate& e,
                       const ProjectOptions& o) {
    refuse_inexpressible(g);
    int in_channel = -1, out_channel = -1;
    for (std::size_t c = 0; c < g.channels.size(); ++c) {
        if (g.channels[c].producer < 0) {
            if (in_channel >= 0) throw InputError("export-hls --project: the graph has more than one input stream");
            in_channel = (int)c;
        }
        if (g.channels[c].consumer < 0) {
            if (out_channel >= 0) throw InputError("export-hls --project: the graph has more than one output stream");
            out_channel = (int)c;
        }
    }
    if (in_channel < 0 || out_channel < 0)
        throw InputError("export-hls --project: the graph needs one point input and one label output");

    std::vector<int> order;
    const auto streams = check::dump_streams(g, &order);
    std::vector<int> index_of(g.channels.size(), -1);
    for (std::size_t i = 0; i < order.size(); ++i) index_of[(std::size_t)order[i]] = (int)i;

    std::vector<StageCode> code;
    for (const auto& s : g.stages) code.push_back(emit_stage(g, s));

    ProjectLayout layout;
    layout.in_bits = g.channels[(std::size_t)in_channel].width_bits();
    layout.out_bits = g.channels[(std::size_t)out_channel].width_bits();
    layout.in_words = streams[(std::size_t)index_of[(std::size_t)in_channel]].words;
    layout.out_words = streams[(std::size_t)index_of[(std::size_t)out_channel]].words;
    layout.input_file = streams[(std::size_t)index_of[(std::size_t)in_channel]].file;

    // stages.h and the translation units of the stage functions.
    std::ostringstream decl;
    decl << "// Generated by hls4pc-sim export-hls --project: the stage functions of hls4pc_top, one a graph\n"
            "// stage (defined in stages_<k>.cpp).\n#pragma once\n#include \"config.h\"\n"
            "#include <ap_int.h>\n#include <hls_stream.h>\n\n";
    for (std::size_t i = 0; i < code.size(); ++i) {
        decl << "void " << code[i].function << "(" << code[i].signature << ");\n";
        for (std::size_t p = 0; p < code[i].discarded_words.size(); ++p)
            if (g.stages[i].outputs[p] < 0)
                decl << "void " << code[i].function << "_discard" << p << "("
                     << StageEmitter::word_stream(code[i].out_bits[p]) << "& in);\n";
    }
    write_file_atomically(out.path("stages.h"), [&](std::ostream& f) { f << decl.str(); });
    const std::size_t units = std::max<std::size_t>(1, std::min<std::size_t>((std::size_t)o.stage_units, code.size()));
    for (std::size_t u = 0; u < units; ++u) {
        const std::size_t from = code.size() * u / units, to = code.size() * (u + 1) / units;
        std::ostringstream f;
        f << "// Generated by hls4pc-sim export-hls --project: stage functions " << g.stages[from].name << " .. "
          << g.stages[to - 1].name << ".\n#include \"config.h\"\n\n"
          << "// The HLS4PC library (no include guards: once a translation unit).\n#include \"hls4pc.hpp\"\n\n"
          << "#include \"glue.hpp\"\n#include \"stages.h\"\n";
        for (std::size_t i = from; i < to; ++i)
            for (const auto& h : code[i].headers) f << "#include \"" << h << "\"\n";
        for (std::size_t i = from; i < to; ++i) {
            const auto& s = g.stages[i];
            f << "\n// " << s.name << " (" << s.kind() << (s.layer.empty() ? "" : ", layer " + s.layer) << ")\n"
              << "void " << code[i].function << "(" << code[i].signature << ") {\n"
              << code[i].body << "}\n";
            for (std::size_t p = 0; p < code[i].discarded_words.size(); ++p)
                if (s.outputs[p] < 0)
                    f << "\n// " << s.name << " output " << p << ": no stage reads it\nvoid " << code[i].function
                      << "_discard" << p << "(" << StageEmitter::word_stream(code[i].out_bits[p]) << "& in) {\n"
                      << "    hls4pc_glue::discard<" << code[i].discarded_words[p] << ", " << code[i].out_bits[p]
                      << ">(in);\n}\n";
        }
        layout.stage_units.push_back("stages_" + std::to_string(u) + ".cpp");
        write_file_atomically(out.path(layout.stage_units.back()), [&](std::ostream& os) { os << f.str(); });
    }

    // top.h, top.cpp: the DATAFLOW region.
    std::ostringstream top_h;
    top_h << "// Generated by hls4pc-sim export-hls --project: the accelerator's top function.\n#pragma once\n"
          << "#include \"config.h\"\n#include <ap_int.h>\n#include <hls_stream.h>\n\n"
          << "#define HLS4PC_TOP_IN_BITS " << layout.in_bits << "   // a point: x, y, z (x in the low bits)\n"
          << "#define HLS4PC_TOP_OUT_BITS " << layout.out_bits << "  // a label\n\n"
          << "void hls4pc_top(hls::stream<ap_uint<HLS4PC_TOP_IN_BITS> >& points_in,\n"
          << "                hls::stream<ap_uint<HLS4PC_TOP_OUT_BITS> >& label_out);\n";
    write_file_atomically(out.path("top.h"), [&](std::ostream& f) { f << top_h.str(); });
    std::ostringstream top;
    top << "// Generated by hls4pc-sim export-hls --project: " << g.model_name << " on " << g.hw_name << ", weights "
        << g.weights_source << ".\n// One DATAFLOW region, one stage function a graph stage, in dataflow order; "
        << "stream depths: " << o.depths_method << ".\n// HLS4PC_TAP records each stream in C simulation "
        << "(csim_tap.hpp) and is empty under synthesis.\n"
        << "#include \"config.h\"\n#include \"top.h\"\n#include \"stages.h\"\n#include \"csim_tap.hpp\"\n\n"
        << "void hls4pc_top(hls::stream<ap_uint<HLS4PC_TOP_IN_BITS> >& points_in,\n"
        << "                hls::stream<ap_uint<HLS4PC_TOP_OUT_BITS> >& label_out) {\n"
        << "#pragma HLS INTERFACE axis port=points_in\n#pragma HLS INTERFACE axis port=label_out\n"
        << "#pragma HLS INTERFACE s_axilite port=return bundle=control\n#pragma HLS DATAFLOW\n\n";
    for (std::size_t c = 0; c < g.channels.size(); ++c) {
        const int ci = order[c];
        const auto& ch = g.channels[(std::size_t)ci];
        if (ch.producer < 0 || ch.consumer < 0) continue;
        const std::string v = channel_var(g, ci, index_of);
        std::uint64_t depth = (std::size_t)ci < o.depths.size() ? o.depths[(std::size_t)ci]
                                                                 : e.fifo_depths.at((std::size_t)ci);
        depth = std::max<std::uint64_t>(depth, 2);
        top << "    " << StageEmitter::word_stream(ch.width_bits()) << " " << v << "(\"" << ch.name << "\");\n"
            << "#pragma HLS STREAM variable=" << v << " depth=" << depth << "\n";
    }
    for (std::size_t i = 0; i < g.stages.size(); ++i)
        for (std::size_t p = 0; p < g.stages[i].outputs.size(); ++p)
            if (g.stages[i].outputs[p] < 0)
                top << "    " << StageEmitter::word_stream(code[i].out_bits[p]) << " " << code[i].function << "_out"
                    << p << "(\"" << g.stages[i].name << ":" << p << " (unread)\");\n#pragma HLS STREAM variable="
                    << code[i].function << "_out" << p << " depth=2\n";
    top << "\n    HLS4PC_TAP(" << index_of[(std::size_t)in_channel] << ", points_in);\n";
    for (std::size_t i = 0; i < g.stages.size(); ++i) {
        const auto& s = g.stages[i];
        std::string args;
        for (int c : s.inputs) args += (args.empty() ? "" : ", ") + channel_var(g, c, index_of);
        for (std::size_t p = 0; p < s.outputs.size(); ++p)
            args += (args.empty() ? "" : ", ") +
                    (s.outputs[p] < 0 ? code[i].function + "_out" + std::to_string(p)
                                      : channel_var(g, s.outputs[p], index_of));
        top << "    " << code[i].function << "(" << args << ");\n";
        for (std::size_t p = 0; p < s.outputs.size(); ++p) {
            if (s.outputs[p] < 0)
                top << "    " << code[i].function << "_discard" << p << "(" << code[i].function << "_out" << p << ");\n";
            else
                top << "    HLS4PC_TAP(" << index_of[(std::size_t)s.outputs[p]] << ", "
                    << channel_var(g, s.outputs[p], index_of) << ");\n";
        }
    }
    top << "}\n";
    write_file_atomically(out.path("top.cpp"), [&](std::ostream& f) { f << top.str(); });

    // Weights, the testbench's stream table, scripts, the static files; config.h, hex/ and
    // manifest.json as export-hls writes them.
    write_project_weights(out, g);
    std::ostringstream tb;
    tb << "// Generated by hls4pc-sim export-hls --project: the dump streams the testbench writes.\n#pragma once\n"
       << "#include <cstddef>\n\nstatic const std::size_t kStreamCount = " << streams.size() << ";\n"
       << "static const char* const kStreamFiles[] = {\n";
    for (const auto& s : streams) tb << "    \"" << s.file << "\",\n";
    std::string manifest = check::dump_manifest_text(g, 0, "hls-csim (export-hls --project tb.cpp)");
    const std::string frames_zero = "\"frames\": 0";
    const auto at = manifest.find(frames_zero);
    if (at == std::string::npos) throw std::logic_error("dump manifest without \"frames\": 0");
    manifest.replace(at, frames_zero.size(), "\"frames\": @FRAMES@");
    tb << "};\nstatic const char* const kInputFile = \"" << layout.input_file << "\";\n"
       << "static const std::size_t kInputWords = " << layout.in_words << ";\n"
       << "static const std::size_t kOutputWords = " << layout.out_words << ";\n"
       << "static const char* const kManifest = R\"hls4pc_manifest(" << manifest << ")hls4pc_manifest\";\n";
    write_file_atomically(out.path("tb_streams.h"), [&](std::ostream& f) { f << tb.str(); });
    write_project_scripts(out, g, layout, o);
    write_file_atomically(out.path("cosim_trace_map.yaml"), [&](std::ostream& f) { f << cosim_trace_map(g, streams); });
    write_file_atomically(out.path("glue.hpp"), [&](std::ostream& f) { f << project_file("glue.hpp"); });
    write_file_atomically(out.path("csim_tap.hpp"), [&](std::ostream& f) { f << project_file("csim_tap.hpp"); });
    write_file_atomically(out.path("csim/hls_stream.h"), [&](std::ostream& f) { f << project_file("hls_stream.h"); });
    write_file_atomically(out.path("tb.cpp"), [&](std::ostream& f) { f << project_file("tb.cpp.in"); });
    write_hls_export(out, g, e, false);
}

}  // namespace hls4pc::hls
