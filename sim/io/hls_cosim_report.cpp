// The C/RTL co-simulation report reader (hls_report.hpp).
//
// The layout is that of real <top>_cosim.rpt files in public repositories: Vivado HLS 2018.3
// and 2019.1 (dhananjaisharma123/SHA_native_datatype, bkushal26/DiagonalSum) and Vitis HLS
// 2023.2 and 2024 (xiongxiongz/hls_cluster_nms, zakk-h/PartitionAcceleratorHLS). A few
// "Key : value." lines (Report time, Solution, Simulation tool), then a '+'/'|' table: a
// header row "RTL | Status | Latency | Interval" (Vitis HLS: "Latency(Clock Cycles)",
// "Interval(Clock Cycles)" and a ninth column "Total Execution Time"), a "min | avg | max"
// row, and one row a language — "|      VHDL|      Pass|  509|  509|  509|  NA|  NA|  NA|".
// A language not simulated has status NA; a failed run reads "Fail" with NA numbers.
// None of them states the tool's version.
#include <fstream>

#include "io/hls_report.hpp"
#include "io/hls_report_detail.hpp"
#include "util/ascii.hpp"
#include "util/error.hpp"
#include "util/file_stamp.hpp"

namespace hls4pc::io {

namespace {

std::vector<std::string> cells_of(const std::string& line) {
    std::vector<std::string> cells;
    std::size_t a = line.find('|');
    while (a != std::string::npos) {
        const std::size_t b = line.find('|', a + 1);
        if (b == std::string::npos) break;
        cells.push_back(ascii_trim(line.substr(a + 1, b - a - 1)));
        a = b;
    }
    return cells;
}

}  // namespace

static CosimReport read_cosim_once(const std::string& path);

CosimReport read_cosim(const std::string& path) {
    return read_unchanged(path, "report", [&] { return read_cosim_once(path); });
}

static CosimReport read_cosim_once(const std::string& path) {
    std::ifstream in(path, std::ios::binary);
    if (!in) throw InputError(path + ": cannot be read");
    CosimReport r;
    r.file = path;
    std::string name = path.substr(path.find_last_of('/') + 1);
    const std::string suffix = "_cosim.rpt";
    if (name.size() > suffix.size() && name.compare(name.size() - suffix.size(), suffix.size(), suffix) == 0)
        r.module = name.substr(0, name.size() - suffix.size());

    bool header = false;
    int n = 0;
    for (std::string line; std::getline(in, line);) {
        ++n;
        if (r.tool.empty() && line.find("Latency") != std::string::npos && line.find('|') != std::string::npos)
            r.tool = line.find("Latency(Clock Cycles)") != std::string::npos ? "Vitis HLS" : "Vivado HLS";
        if (!header) {
            const auto colon = line.find(':');
            if (colon != std::string::npos && ascii_trim(line.substr(0, colon)) == "Version") {
                std::string v = ascii_trim(line.substr(colon + 1));
                if (!v.empty() && v.back() == '.') v.pop_back();
                r.version = v.substr(0, v.find(' '));
            }
            // "+   RTL    +  Status  +---...": the row that names the columns.
            if (line.find("RTL") != std::string::npos && line.find("Status") != std::string::npos) header = true;
            continue;
        }
        const auto cells = cells_of(line);
        if (cells.size() < 8 || cells[0].empty()) continue;  // rules, the min/avg/max row
        if (cells[1] == "NA") continue;                       // that language was not simulated
        const std::string where = path + ":" + std::to_string(n) + ": " + cells[0] + " row, ";
        static const char* columns[] = {"latency min", "latency avg", "latency max",
                                        "interval min", "interval avg", "interval max"};
        std::optional<std::uint64_t> v[6];
        for (int i = 0; i < 6; ++i) v[i] = detail::parse_cycles(cells[2 + i], where + columns[i]);
        for (int g = 0; g < 6; g += 3) {
            const auto &lo = v[g], &avg = v[g + 1], &hi = v[g + 2];
            if (lo && hi && *lo > *hi)
                throw InputError(where + columns[g] + " " + std::to_string(*lo) + " > max " + std::to_string(*hi));
            if (avg && ((lo && *avg < *lo) || (hi && *avg > *hi)))
                throw InputError(where + columns[g + 1] + " " + std::to_string(*avg) + " outside min..max");
        }
        CosimReport::Run run;
        run.language = cells[0];
        run.status = cells[1];
        run.latency = {v[0], v[2]};
        run.latency_avg = v[1];
        run.interval = {v[3], v[5]};
        run.interval_avg = v[4];
        r.runs.push_back(run);
    }
    if (!header)
        throw InputError(path + ": no table of RTL runs (a 'RTL | Status | Latency | Interval' header): "
                                "not a Vivado/Vitis HLS cosim report");
    return r;
}

}  // namespace hls4pc::io
