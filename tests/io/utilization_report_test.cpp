// Vivado `report_utilization -hierarchical` tables and FINN's post_synth_resources.json
// (io/utilization_report.hpp): hand-written fixtures in the tools' layouts
// (tests/io/fixtures/vivado_{2019_2,2022_2}_utilization_hier.rpt, finn_post_synth_resources.json;
// the layouts' sources are named in utilization_report.cpp and finn_report.cpp), the values
// the reader must take from them, and malformed variants made from them: each an InputError
// naming the file and the line.
#include <catch2/catch.hpp>

#include <filesystem>
#include <fstream>
#include <regex>
#include <string>

#include "io/utilization_report.hpp"
#include "support/fixtures.hpp"
#include "support/run_cli.hpp"
#include "support/scratch.hpp"
#include "util/error.hpp"

using namespace hls4pc;
using Catch::Contains;
namespace fs = std::filesystem;

namespace {

const io::UtilizationRow& row(const io::UtilizationReport& r, const std::string& path_suffix) {
    for (const auto& x : r.rows)
        if (x.path.size() >= path_suffix.size() &&
            x.path.compare(x.path.size() - path_suffix.size(), path_suffix.size(), path_suffix) == 0)
            return x;
    FAIL("no row " << path_suffix);
    throw std::logic_error("unreachable");
}

// The fixture's text with the first match of `re` replaced, written to `dir/name`.
std::string variant(const fs::path& dir, const std::string& name, const std::string& fixture_name, const std::string& re,
                    const std::string& with) {
    const std::string text = testsupport::slurp(testsupport::io_fixture(fixture_name));
    const std::string changed = std::regex_replace(text, std::regex(re), with, std::regex_constants::format_first_only);
    REQUIRE(changed != text);
    const std::string path = (dir / name).string();
    std::ofstream(path) << changed;
    return path;
}

// The 1-based line of the first line of `path` containing `needle`.
int line_of(const std::string& path, const std::string& needle) {
    std::ifstream in(path);
    int n = 0;
    for (std::string l; std::getline(in, l);) {
        ++n;
        if (l.find(needle) != std::string::npos) return n;
    }
    return 0;
}

}  // namespace

TEST_CASE("utilization report: Vivado 2019.2 hierarchical table", "[io][utilization]") {
    const std::string f = testsupport::io_fixture("vivado_2019_2_utilization_hier.rpt");
    const auto r = io::read_utilization_report(f);
    CHECK(r.version == "2019.2");
    CHECK(r.design == "design_1_wrapper");
    CHECK(r.device == "7z045ffg900-2");
    CHECK(r.design_state == "Synthesized");
    CHECK(r.dsp_column == "DSP48 Blocks");
    CHECK(r.columns.size() == 10);
    REQUIRE(r.rows.size() > 20);
    CHECK(r.rows.front().instance == "design_1_wrapper");
    CHECK(r.rows.front().module == "(top)");
    CHECK(r.rows.front().depth == 0);
    CHECK(r.rows.front().parent == -1);

    const auto& g = row(r, "/stage_s1_group_U0");
    CHECK(g.path == "design_1_wrapper/design_1_i/hls4pc_top_0/inst/stage_s1_group_U0");
    CHECK(g.depth == 4);
    CHECK(g.line == line_of(f, "stage_s1_group_U0"));
    CHECK(g.module == "stage_s1_group");
    CHECK(g.total_luts == 14964);
    CHECK(*g.logic_luts == 14900);
    CHECK(*g.lutrams == 0);
    CHECK(*g.srls == 64);
    CHECK(g.ffs == 4950);
    CHECK(g.ramb36 == 4);
    CHECK(g.ramb18 == 7);
    CHECK(*g.dsp == 0);
    CHECK_FALSE(g.uram);
    CHECK(r.rows[(std::size_t)g.parent].instance == "inst");
    // A child two levels down, and its parent chain.
    const auto& d = row(r, "/grp_knn_fu_130/dist_buf_U");
    CHECK(d.depth == 6);
    CHECK(r.rows[(std::size_t)d.parent].instance == "grp_knn_fu_130");
    CHECK(d.ramb18 == 2);
    const auto& fifo = row(r, "/s005_U");
    CHECK(fifo.module == "fifo_w64_d21720_A");
    CHECK(fifo.ramb36 == 43);
    // A level after a deeper one: back to its own parent.
    const auto& ps = row(r, "/processing_system7_0");
    CHECK(ps.depth == 2);
    CHECK(r.rows[(std::size_t)ps.parent].instance == "design_1_i");
    CHECK(r.rows.back().instance == "rst_ps7_0_100M");
    CHECK(*r.rows.back().srls == 1);
}

TEST_CASE("utilization report: Vivado 2022.2 layout (DSP Blocks, a level's own primitives, a note)",
          "[io][utilization]") {
    const std::string f = testsupport::io_fixture("vivado_2022_2_utilization_hier.rpt");
    const auto r = io::read_utilization_report(f);
    CHECK(r.version == "2022.2");
    CHECK(r.device == "xc7z045ffg900-2");
    CHECK(r.dsp_column == "DSP Blocks");
    const auto& own = r.rows[1];
    CHECK(own.instance == "(top_wrapper)");
    CHECK(own.depth == 1);
    CHECK(own.module == "(top)");
    const auto& t = row(r, "top_wrapper/top_i/hls4pc_top_0/stage_s1_transfer_U0");
    CHECK(t.module == "hls4pc_top_stage_s1_transfer");
    CHECK(t.total_luts == 4514);
    CHECK(*t.lutrams == 544);
    CHECK(*t.srls == 64);
    CHECK(t.ffs == 2418);
    // The note under the table is not a row.
    CHECK(r.rows.back().instance == "rst_ps7_0_100M");
}

TEST_CASE("utilization report: percentages, URAM and a table without LUTRAM columns", "[io][utilization]") {
    testsupport::ScratchDir d("util-variants");
    const std::string p = d.file("pct.rpt");
    std::ofstream(p) << "1. Utilization by Hierarchy\n---------------------------\n\n"
                        "+--------------+--------+--------------+-----------+------------+-----------+----------+"
                        "----------+--------------+\n"
                        "|   Instance   | Module |  Total LUTs  |    FFs    |   RAMB36   |   RAMB18  |   URAM   |"
                        " Logic LUTs | DSP48 Blocks |\n"
                        "+--------------+--------+--------------+-----------+------------+-----------+----------+"
                        "----------+--------------+\n"
                        "| top          |  (top) | 26326(2.23%) | 758(3.21%) | 112(5.19%) | 64(1.48%) | 2(0.10%) |"
                        " 26000(2.2%) |     3(0.05%) |\n"
                        "|   stage_a_U0 |  a     |   100(0.01%) |  50(0.01%) |   0(0.00%) |  1(0.02%) | 0(0.00%) |"
                        "    90(0.0%) |     0(0.00%) |\n"
                        "+--------------+--------+--------------+-----------+------------+-----------+----------+"
                        "----------+--------------+\n";
    const auto r = io::read_utilization_report(p);
    REQUIRE(r.rows.size() == 2);
    CHECK(r.rows[0].total_luts == 26326);
    CHECK(r.rows[0].ffs == 758);
    CHECK(r.rows[0].ramb36 == 112);
    CHECK(*r.rows[0].uram == 2);
    CHECK(*r.rows[0].dsp == 3);
    CHECK(*r.rows[1].logic_luts == 90);
    CHECK_FALSE(r.rows[1].lutrams);  // no such column
    CHECK(r.rows[1].path == "top/stage_a_U0");
}

TEST_CASE("utilization report: malformed tables name the file and the line", "[io][utilization]") {
    testsupport::ScratchDir d("util-bad");
    const std::string base = "vivado_2019_2_utilization_hier.rpt";
    {
        const std::string p = d.file("none.rpt");
        std::ofstream(p) << "Copyright 1986-2019 Xilinx, Inc. All Rights Reserved.\n\nUtilization Design Information\n";
        CHECK_THROWS_WITH(io::read_utilization_report(p), Contains(p + ":3") && Contains("| Instance |"));
    }
    {
        const std::string p = variant(d.path, "nocol.rpt", base, R"(\|  FFs  \|)", "|  FFX  |");
        CHECK_THROWS_WITH(io::read_utilization_report(p),
                          Contains(p + ":" + std::to_string(line_of(p, "Instance"))) && Contains("'FFs'"));
    }
    {
        const std::string p = variant(d.path, "nan.rpt", base, R"(\|  4950 \|)", "|  49x0 |");
        CHECK_THROWS_WITH(io::read_utilization_report(p),
                          Contains(p + ":" + std::to_string(line_of(p, "49x0"))) && Contains("'49x0'") &&
                              Contains("stage_s1_group_U0") && Contains("'FFs'") && Contains("whole count"));
    }
    {
        const std::string p = variant(d.path, "cells.rpt", base, R"(\|      7 \|            0 \|\n\|           grp_urs)",
                                      "|            0 |\n|           grp_urs");
        CHECK_THROWS_WITH(io::read_utilization_report(p),
                          Contains(p + ":" + std::to_string(line_of(p, "stage_s1_group_U0"))) && Contains("9 cells") &&
                              Contains("expected 10"));
    }
    {
        const std::string p = variant(d.path, "indent.rpt", base, R"(\|           grp_urs_fu_118  )", "|             grp_urs_fu_118");
        CHECK_THROWS_WITH(io::read_utilization_report(p),
                          Contains(p + ":" + std::to_string(line_of(p, "grp_urs_fu_118"))) && Contains("depth"));
    }
    {
        const std::string p = variant(d.path, "odd.rpt", base, R"(\|           grp_urs_fu_118 )", "|            grp_urs_fu_118");
        CHECK_THROWS_WITH(io::read_utilization_report(p),
                          Contains(p + ":" + std::to_string(line_of(p, "grp_urs_fu_118"))) && Contains("indented"));
    }
    CHECK_THROWS_WITH(io::read_utilization_report(d.file("missing.rpt")), Contains("missing.rpt") && Contains("cannot be read"));
}

TEST_CASE("FINN post_synth_resources.json: nodes, (top) and the DSP key of both FINN generations",
          "[io][utilization][finn]") {
    const std::string f = testsupport::io_fixture("finn_post_synth_resources.json");
    const auto r = io::read_finn_post_synth(f);
    REQUIRE(r.top);
    CHECK(r.top->lut == 24718);
    CHECK(r.top->bram36 == 26);
    REQUIRE(r.nodes.size() == 6);
    // File order, not the JSON library's key order.
    CHECK(r.nodes[0].name == "StreamingFIFO_rtl_0");
    CHECK(r.nodes[1].name == "MVAU_hls_0");
    CHECK(r.nodes[1].line == line_of(f, "\"MVAU_hls_0\""));
    CHECK(r.nodes[1].lut == 3188);
    CHECK(*r.nodes[1].srl == 64);
    CHECK(r.nodes[1].ff == 2231);
    CHECK(*r.nodes[1].dsp == 0);
    CHECK(r.nodes[4].bram36 == 4);
    CHECK(r.nodes[4].bram18 == 1);
    CHECK_FALSE(r.nodes[4].uram);

    testsupport::ScratchDir d("finn-variants");
    const std::string old = d.file("old.json");
    std::ofstream(old) << "{\"(top)\": {\"LUT\": 5, \"FF\": 6, \"BRAM_36K\": 0, \"BRAM_18K\": 1, \"DSP48\": 7},\n"
                          " \"StreamingFCLayer_Batch_0\": {\"LUT\": 1, \"FF\": 2, \"BRAM_36K\": 0, \"BRAM_18K\": 0, "
                          "\"URAM\": 3, \"DSP48\": 4}}\n";
    const auto o = io::read_finn_post_synth(old);
    CHECK(*o.top->dsp == 7);
    CHECK(*o.nodes.at(0).dsp == 4);
    CHECK(*o.nodes.at(0).uram == 3);
    CHECK_FALSE(o.nodes.at(0).srl);
}

TEST_CASE("FINN post_synth_resources.json: malformed files name the file, node, key and line", "[io][utilization][finn]") {
    testsupport::ScratchDir d("finn-bad");
    auto write = [&](const std::string& name, const std::string& text) {
        const std::string p = d.file(name);
        std::ofstream(p) << text;
        return p;
    };
    std::string p = write("syntax.json", "{\n  \"MVAU_hls_0\": {\n    \"LUT\": 12,\n    \"FF\" 3\n  }\n}\n");
    CHECK_THROWS_WITH(io::read_finn_post_synth(p), Contains(p) && Contains("not JSON") && Contains("line 4"));
    p = write("array.json", "[1, 2]\n");
    CHECK_THROWS_WITH(io::read_finn_post_synth(p), Contains(p) && Contains("array"));
    p = write("node.json", "{\n  \"MVAU_hls_0\": 12\n}\n");
    CHECK_THROWS_WITH(io::read_finn_post_synth(p), Contains(p + ":2") && Contains("MVAU_hls_0") && Contains("object"));
    p = write("text.json",
              "{\n  \"MVAU_hls_0\": {\n    \"LUT\": 12,\n    \"FF\": \"many\",\n    \"BRAM_36K\": 0,\n    \"BRAM_18K\": 0\n  }\n}\n");
    CHECK_THROWS_WITH(io::read_finn_post_synth(p), Contains(p + ":4") && Contains("'FF'") && Contains("\"many\"") &&
                                                       Contains("whole count"));
    p = write("negative.json", "{\"a\": {\"LUT\": -1, \"FF\": 0, \"BRAM_36K\": 0, \"BRAM_18K\": 0}}");
    CHECK_THROWS_WITH(io::read_finn_post_synth(p), Contains(p + ":1") && Contains("'LUT'") && Contains("-1"));
    p = write("fraction.json", "{\"a\": {\"LUT\": 1.5, \"FF\": 0, \"BRAM_36K\": 0, \"BRAM_18K\": 0}}");
    CHECK_THROWS_WITH(io::read_finn_post_synth(p), Contains("1.5"));
    p = write("missing.json", "{\n  \"(top)\": {\"LUT\": 1, \"FF\": 2, \"BRAM_36K\": 0}\n}\n");
    CHECK_THROWS_WITH(io::read_finn_post_synth(p), Contains(p + ":2") && Contains("(top)") && Contains("'BRAM_18K'"));
}
