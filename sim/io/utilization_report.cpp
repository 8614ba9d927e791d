// The `report_utilization -hierarchical` reader (utilization_report.hpp).
//
// Layout, from real reports in public repositories: Vivado 2019.2 reports of 7-series parts
// end their header "| RAMB36 | RAMB18 | DSP48 Blocks |" (and 2019.x reports of UltraScale+
// parts put "| URAM |" before it, e.g. the emp-fwk tables of CMS L1 firmware READMEs); from
// Vivado 2020.2 on it is "| DSP Blocks |" (a 2020.2 xcu280 report with "| URAM |", 2023/2025
// reports of UltraScale+ and Versal parts). Above the table: the copyright line, a dashed
// rule, "| Tool Version : Vivado v.2019.2 (lin64) Build ...", "| Design : ...", "| Device :
// ...", "| Design State : Synthesized", a rule, "Utilization Design Information", "Table of
// Contents", "1. Utilization by Hierarchy". The table is framed by "+---+---+" rules: a
// centred header row, then one row an instance — the Instance cell left-aligned after one
// space and indented two spaces a hierarchy level, Module right-aligned ("(top)" for the
// first row), counts right-aligned. A row "(name)" (Module "(top)") holds the primitives of
// that level outside its sub-instances. With -hierarchical_percentage every count reads
// "26326(2.23%)". The closing rule is often followed by "* Note: The sum of lower-level
// cells may be larger than their parent cells total, due to cross-hierarchy LUT combining".
#include <cctype>
#include <fstream>
#include <map>
#include <sstream>

#include "io/hls_report_detail.hpp"
#include "io/utilization_report.hpp"
#include "util/ascii.hpp"
#include "util/error.hpp"
#include "util/file_stamp.hpp"

namespace hls4pc::io {

namespace {

// The raw cells between '|' of a table line (untrimmed: the Instance cell's indentation
// is the hierarchy); `closed` tells whether the line ends with '|'.
std::vector<std::string> raw_cells(const std::string& line, bool* closed) {
    std::vector<std::string> cells;
    std::string t = line;
    while (!t.empty() && (t.back() == '\r' || t.back() == ' ' || t.back() == '\t')) t.pop_back();
    *closed = t.size() > 1 && t.back() == '|';
    std::size_t a = t.find('|');
    while (a != std::string::npos) {
        const std::size_t b = t.find('|', a + 1);
        if (b == std::string::npos) break;
        cells.push_back(t.substr(a + 1, b - a - 1));
        a = b;
    }
    return cells;
}

// "1234" or "1234(0.56%)" -> 1234; InputError naming the place otherwise.
double count_of(const std::string& cell, const std::string& where) {
    std::string v = ascii_trim(cell);
    const std::size_t paren = v.find('(');
    if (paren != std::string::npos && paren > 0 && v.back() == ')' && v.find('%', paren) != std::string::npos)
        v = ascii_trim(v.substr(0, paren));
    bool digits = !v.empty();
    for (char c : v) digits = digits && std::isdigit((unsigned char)c);
    if (!digits || v.size() > 15) throw_bad_value(where, ascii_trim(cell), "a non-negative whole count of primitives");
    return std::stod(v);
}

std::string header_value(const std::string& line, const std::string& key) {
    // "| Tool Version : Vivado v.2019.2 (lin64) Build 2708876 ..."
    const std::size_t bar = line.find('|'), colon = line.find(':');
    if (bar != 0 || colon == std::string::npos) return "";
    if (ascii_trim(line.substr(1, colon - 1)) != key) return "";
    return ascii_trim(line.substr(colon + 1));
}

}  // namespace

static UtilizationReport read_utilization_report_once(const std::string& path);

UtilizationReport read_utilization_report(const std::string& path) {
    return read_unchanged(path, "report", [&] { return read_utilization_report_once(path); });
}

static UtilizationReport read_utilization_report_once(const std::string& path) {
    std::ifstream in(path, std::ios::binary);
    if (!in) throw InputError(path + ": cannot be read");
    UtilizationReport r;
    r.file = path;

    std::map<std::string, int> col;  // header cell -> index
    int header_line = 0;
    bool in_rows = false, done = false;
    int n = 0;
    std::size_t base_indent = 0;
    std::vector<int> stack;  // row indices of the open levels
    for (std::string line; std::getline(in, line);) {
        ++n;
        if (!line.empty() && line.back() == '\r') line.pop_back();
        if (done) continue;
        if (header_line == 0) {
            if (auto v = header_value(line, "Tool Version"); !v.empty()) {
                const std::size_t at = v.find("v.");
                if (at != std::string::npos) r.version = v.substr(at + 2, v.find(' ', at) - at - 2);
            }
            if (auto v = header_value(line, "Design"); !v.empty()) r.design = v;
            if (auto v = header_value(line, "Device"); !v.empty()) r.device = v;
            if (auto v = header_value(line, "Design State"); !v.empty()) r.design_state = v;
            bool closed = false;
            const auto cells = raw_cells(line, &closed);
            if (!closed || cells.size() < 3 || ascii_trim(cells[0]) != "Instance") continue;
            header_line = n;
            for (std::size_t i = 0; i < cells.size(); ++i) {
                r.columns.push_back(ascii_trim(cells[i]));
                col[r.columns.back()] = (int)i;
            }
            for (const char* need : {"Total LUTs", "FFs", "RAMB36", "RAMB18"})
                if (!col.count(need))
                    throw InputError(path + ":" + std::to_string(n) + ": the hierarchical table has no '" + need +
                                     "' column (expected the columns of `report_utilization -hierarchical`: Instance, "
                                     "Module, Total LUTs, Logic LUTs, LUTRAMs, SRLs, FFs, RAMB36, RAMB18, [URAM,] "
                                     "DSP48 Blocks / DSP Blocks)");
            for (const char* d : {"DSP Blocks", "DSP48 Blocks"})
                if (col.count(d)) r.dsp_column = d;
            continue;
        }
        const std::size_t first = line.find_first_not_of(" \t");
        if (first == std::string::npos || line[first] == '+') {
            // A blank line or a '+---+' rule: the rule under the header and the closing one.
            if (in_rows && first == std::string::npos) done = true;
            continue;
        }
        if (line[first] != '|') {
            if (in_rows) done = true;  // text after the table
            continue;
        }
        bool closed = false;
        const auto cells = raw_cells(line, &closed);
        const std::string at = path + ":" + std::to_string(n);
        if (!closed || cells.size() != r.columns.size())
            throw InputError(at + ": a row of " + std::to_string(cells.size()) + (closed ? "" : "+") +
                             " cells, expected " + std::to_string(r.columns.size()) + " as the header at line " +
                             std::to_string(header_line) + " ('|'-separated, closed by '|')");
        UtilizationRow row;
        row.line = n;
        const std::string& inst = cells[(std::size_t)col["Instance"]];
        const std::size_t lead = inst.find_first_not_of(' ');
        row.instance = ascii_trim(inst);
        if (row.instance.empty()) throw InputError(at + ": the Instance cell is empty (expected an instance name)");
        if (r.rows.empty()) base_indent = lead;
        if (lead < base_indent || (lead - base_indent) % 2 != 0)
            throw InputError(at + ": instance '" + row.instance + "' is indented " + std::to_string(lead) +
                             " spaces; expected the first row's " + std::to_string(base_indent) +
                             " plus two a hierarchy level");
        row.depth = (int)((lead - base_indent) / 2);
        if (r.rows.empty() ? row.depth != 0 : row.depth > (int)stack.size())
            throw InputError(at + ": instance '" + row.instance + "' is at depth " + std::to_string(row.depth) +
                             ", more than one level below the row above it (depth " +
                             std::to_string((int)stack.size() - 1) + ")");
        if (!r.rows.empty() && row.depth == 0)
            throw InputError(at + ": a second top-level instance '" + row.instance +
                             "' (expected one hierarchy under the first row, '" + r.rows.front().instance + "')");
        stack.resize((std::size_t)row.depth);
        row.parent = stack.empty() ? -1 : stack.back();
        row.path = row.parent < 0 ? row.instance : r.rows[(std::size_t)row.parent].path + "/" + row.instance;
        if (col.count("Module")) row.module = ascii_trim(cells[(std::size_t)col["Module"]]);
        auto num = [&](const char* name) {
            return count_of(cells[(std::size_t)col[name]], at + ": instance '" + row.instance + "', column '" + name + "'");
        };
        auto opt = [&](const char* name) -> std::optional<double> {
            if (!col.count(name)) return std::nullopt;
            return num(name);
        };
        row.total_luts = num("Total LUTs");
        row.ffs = num("FFs");
        row.ramb36 = num("RAMB36");
        row.ramb18 = num("RAMB18");
        row.logic_luts = opt("Logic LUTs");
        row.lutrams = opt("LUTRAMs");
        row.srls = opt("SRLs");
        row.uram = opt("URAM");
        if (!r.dsp_column.empty()) row.dsp = num(r.dsp_column.c_str());
        stack.push_back((int)r.rows.size());
        r.rows.push_back(std::move(row));
        in_rows = true;
    }
    if (header_line == 0)
        throw InputError(path + ":" + std::to_string(n) +
                         ": end of file without a hierarchical utilization table (expected a header row '| Instance | "
                         "Module | Total LUTs | ... |' as `report_utilization -hierarchical` writes): not such a report");
    if (r.rows.empty())
        throw InputError(path + ":" + std::to_string(header_line) +
                         ": the hierarchical table has a header but no instance rows");
    return r;
}

}  // namespace hls4pc::io
