// The csynth.xml reader (hls_report.hpp), on tinyxml2.
//
// The layouts are those of real reports in public repositories (read for the facts only;
// the tests' fixtures are written by hand):
// - Vivado HLS 2018.3: tony2278/Xilinx-Vivado-HLS, yu-zou/CTREncryption, joego2124/1195Lab5;
//   2019.1: JaneCrystal1874/HLS_BoostingTree, ataryan4561/unique_paths, bkushal26/DiagonalSum,
//   mzrghorbani/lr_hls_dev; 2019.2: teozax/fishery (CCL_csynth.xml: three levels of loops).
//   One module a file (csynth.xml is a copy of <top>_csynth.xml). <profile> holds
//   ReportVersion/Version, UserAssignments (Part, TopModelName, TargetClockPeriod),
//   PerformanceEstimates: SummaryOfTimingAnalysis/EstimatedClockPeriod,
//   SummaryOfOverallLatency (Best-/Average-/Worst-caseLatency, Interval-min/-max, a
//   function pipeline's PipelineInitiationInterval), SummaryOfLoopLatency: one element a
//   loop, named by its label ("loop_dim", flattened "a_b", "exloop2.2") or <Loop1>/<Loop1.1>
//   for the report's "Loop 1"/"Loop 1.1"; in it TripCount, Latency, and IterationLatency
//   (unpipelined) or PipelineII + PipelineDepth (pipelined); nested loops are child
//   elements. A range is <range><min>..</min><max>..</max></range>, unknown is "undef".
//   AreaEstimates/Resources: BRAM_18K, DSP48E, FF, LUT, URAM.
// - Vitis HLS 2020.2: hashi0203/Vitis_HLS_Gaussian, zakk-h/PartitionAcceleratorHLS; 2022.1:
//   Taise228/topk_sort, ayumiohno/mnist_depthwise_hls, agustinsilva447/hls_div; 2022.2:
//   boyiwei/Sort-Acceleration; 2023.2: xiongxiongz/hls_cluster_nms,
//   kangaroo-0000/systolic-array-hls; 2024.1: deck11/weighted_round_robin_arbiter.
//   The same summary (UserAssignments gains FlowTarget, Resources has DSP, loops gain Slack,
//   AbsoluteTimeLatency and InstanceList), then, in the top's csynth.xml only, RTLDesignHierarchy
//   and ModuleInformation: one <Module> per RTL module (the top's too), with Name, Loops,
//   PerformanceEstimates (SummaryOfTimingAnalysis with TargetClockPeriod; SummaryOfOverallLatency
//   with PipelineInitiationInterval "3 ~ 101" in place of Interval-min/max; loops with
//   <Name>, PipelineType yes/no, Latency as text "1 ~ 99", TripCount/IterationLatency as
//   <range>, and PipelineDepth copied from the iteration latency for unpipelined loops) and
//   AreaEstimates/Resources (FF, LUT, BRAM_18K, DSP with AVAIL_*/UTIL_* beside them).
#include "io/hls_report.hpp"

#include <tinyxml2.h>

#include <algorithm>
#include <cctype>
#include <cerrno>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <set>

#include "io/hls_report_detail.hpp"
#include "util/error.hpp"
#include "util/ascii.hpp"
#include "util/file_stamp.hpp"

namespace hls4pc::io {

namespace fs = std::filesystem;
using tinyxml2::XMLElement;

namespace detail {

std::optional<std::uint64_t> parse_cycles(const std::string& raw, const std::string& where) {
    const std::string t = ascii_trim(raw);
    if (t == "undef" || t == "NA") return std::nullopt;
    const auto v = parse_quantity(t, where);
    if (std::floor(*v) != *v) throw_bad_value(where, t, "a whole number of cycles");
    return (std::uint64_t)*v;
}

std::optional<double> parse_quantity(const std::string& raw, const std::string& where) {
    const std::string t = ascii_trim(raw);
    if (t == "undef" || t == "NA") return std::nullopt;
    char* end = nullptr;
    errno = 0;
    const double v = t.empty() ? NAN : std::strtod(t.c_str(), &end);
    // strtod would take "nan", "inf" and hex: a report writes none of them.
    const bool plain = !t.empty() && t.find_first_not_of("0123456789.eE+-") == std::string::npos;
    if (!plain || !end || *end || std::isnan(v)) throw_bad_value(where, t, "a number or 'undef'");
    if (v < 0) throw_bad_value(where, t, "a non-negative number");
    if ((errno == ERANGE && v > 1) || v > kAbsurd) throw_bad_value(where, t, "at most 1e15 (an absurd count)");
    return v;
}

static bool loop_number(const std::string& s) {  // "1", "1.2", "12.3.1"
    if (s.empty() || s.front() == '.' || s.back() == '.' || s.find("..") != std::string::npos) return false;
    return s.find_first_not_of("0123456789.") == std::string::npos;
}

std::string loop_name_of_element(const std::string& e) {
    return e.size() > 4 && e.compare(0, 4, "Loop") == 0 && loop_number(e.substr(4)) ? "Loop " + e.substr(4) : e;
}

std::string loop_element_of_name(const std::string& name) {
    if (name.size() > 5 && name.compare(0, 5, "Loop ") == 0 && loop_number(name.substr(5))) return "Loop" + name.substr(5);
    if (name.empty() || !(std::isalpha((unsigned char)name[0]) || name[0] == '_')) return "";
    for (char c : name)
        if (!(std::isalnum((unsigned char)c) || c == '_' || c == '-' || c == '.')) return "";
    // A label the tool would have turned into "Loop 1" cannot come back as itself.
    return loop_name_of_element(name) == name ? name : "";
}

}  // namespace detail

namespace {

const XMLElement* find(const XMLElement* e, const std::string& path) {
    std::size_t start = 0;
    while (e) {
        const std::size_t slash = path.find('/', start);
        e = e->FirstChildElement(path.substr(start, slash - start).c_str());
        if (slash == std::string::npos) break;
        start = slash + 1;
    }
    return e;
}

std::string text_of(const XMLElement* e) { return e && e->GetText() ? ascii_trim(e->GetText()) : ""; }

const std::set<std::string>& loop_fields() {
    // The elements of a loop that are not loops (every version above); a loop nested in it is
    // any other child with elements of its own.
    static const std::set<std::string> f = {"Name", "Slack", "TripCount", "Latency", "AbsoluteTimeLatency",
                                            "IterationLatency", "PipelineII", "PipelineDepth", "PipelineType",
                                            "InstanceList", "unit"};
    return f;
}

class Reader {
public:
    explicit Reader(const std::string& file) : file_(file) {}

    std::vector<HlsModuleReport> read() {
        std::error_code ec;
        if (!fs::is_regular_file(file_, ec)) throw InputError(file_ + ": cannot be read (no such file)");
        tinyxml2::XMLDocument doc;
        const auto err = doc.LoadFile(file_.c_str());
        if (err == tinyxml2::XML_ERROR_FILE_NOT_FOUND || err == tinyxml2::XML_ERROR_FILE_COULD_NOT_BE_OPENED ||
            err == tinyxml2::XML_ERROR_FILE_READ_ERROR)
            throw InputError(file_ + ": cannot be read");
        if (err != tinyxml2::XML_SUCCESS)
            throw InputError(file_ + ":" + std::to_string(doc.ErrorLineNum()) + ": malformed XML: " + doc.ErrorStr());
        const XMLElement* profile = doc.RootElement();
        if (!profile || std::string(profile->Name()) != "profile")
            throw InputError(file_ + ":" + std::to_string(profile ? profile->GetLineNum() : 1) +
                             ": no <profile> (the root is <" + (profile ? profile->Name() : "") +
                             ">): not a Vivado/Vitis HLS csynth report");
        HlsModuleReport top;
        top.file = file_;
        top.version = text_of(find(profile, "ReportVersion/Version"));
        top.tool = tool_of(profile, top.version);
        top.module = text_of(find(profile, "UserAssignments/TopModelName"));
        top.part = text_of(find(profile, "UserAssignments/Part"));
        top.target_clock_ns = quantity(find(profile, "UserAssignments/TargetClockPeriod"));
        const XMLElement* pe = find(profile, "PerformanceEstimates");
        summary(top, pe);
        resources(top, find(profile, "AreaEstimates/Resources"));
        std::vector<HlsModuleReport> out{top};
        // The top's own block repeats the summary above (same numbers): the summary stays.
        for (const XMLElement* b = find(profile, "ModuleInformation/Module"); b; b = b->NextSiblingElement("Module")) {
            HlsModuleReport m;
            m.file = file_;
            m.tool = top.tool;
            m.version = top.version;
            m.part = top.part;
            m.module = text_of(b->FirstChildElement("Name"));
            if (m.module == top.module) continue;
            const XMLElement* mpe = b->FirstChildElement("PerformanceEstimates");
            m.target_clock_ns = quantity(find(mpe, "SummaryOfTimingAnalysis/TargetClockPeriod"));
            if (!m.target_clock_ns) m.target_clock_ns = top.target_clock_ns;
            summary(m, mpe);
            resources(m, find(b, "AreaEstimates/Resources"));
            out.push_back(std::move(m));
        }
        return out;
    }

private:
    std::string where(const XMLElement* e) const {
        std::string path;
        for (const tinyxml2::XMLNode* n = e; n && n->ToElement(); n = n->Parent()) {
            const std::string name = n->ToElement()->Name();
            if (name == "profile" && !n->Parent()->ToElement()) break;
            path = path.empty() ? name : name + "/" + path;
        }
        return file_ + ":" + std::to_string(e->GetLineNum()) + ": " + path;
    }

    std::optional<double> quantity(const XMLElement* e) const {
        return e ? detail::parse_quantity(e->GetText() ? e->GetText() : "", where(e)) : std::nullopt;
    }
    std::optional<std::uint64_t> cycles(const XMLElement* e) const {
        return e ? detail::parse_cycles(e->GetText() ? e->GetText() : "", where(e)) : std::nullopt;
    }

    // A number, "a ~ b" (Vitis HLS module blocks), <range><min/><max/></range>, or undef.
    CycleRange range(const XMLElement* e) const {
        CycleRange r;
        if (!e) return r;
        if (const XMLElement* rg = e->FirstChildElement("range")) {
            const XMLElement *lo = rg->FirstChildElement("min"), *hi = rg->FirstChildElement("max");
            if (!lo || !hi) throw InputError(where(rg) + ": expected <min> and <max> in it");
            r.min = cycles(lo);
            r.max = cycles(hi);
        } else {
            const std::string t = text_of(e);
            const auto tilde = t.find('~');
            if (tilde == std::string::npos) {
                r.min = r.max = detail::parse_cycles(t, where(e));
            } else {
                r.min = detail::parse_cycles(t.substr(0, tilde), where(e));
                r.max = detail::parse_cycles(t.substr(tilde + 1), where(e));
            }
        }
        check(r, e);
        return r;
    }
    void check(const CycleRange& r, const XMLElement* at) const {
        if (r.known() && *r.min > *r.max)
            throw InputError(where(at) + ": min " + std::to_string(*r.min) + " > max " + std::to_string(*r.max));
    }
    // Two single numbers that make a range (Best-/Worst-caseLatency, Interval-min/-max).
    CycleRange pair(const XMLElement* lo, const XMLElement* hi) const {
        CycleRange r{range(lo).min, range(hi).max};
        check(r, hi ? hi : lo);
        return r;
    }

    void summary(HlsModuleReport& m, const XMLElement* pe) const {
        if (!pe) return;
        m.estimated_clock_ns = quantity(find(pe, "SummaryOfTimingAnalysis/EstimatedClockPeriod"));
        if (const XMLElement* ol = pe->FirstChildElement("SummaryOfOverallLatency")) {
            m.latency = pair(ol->FirstChildElement("Best-caseLatency"), ol->FirstChildElement("Worst-caseLatency"));
            const XMLElement *lo = ol->FirstChildElement("Interval-min"), *hi = ol->FirstChildElement("Interval-max");
            m.interval = lo || hi ? pair(lo, hi) : range(ol->FirstChildElement("PipelineInitiationInterval"));
        }
        for (const XMLElement* s = pe->FirstChildElement("SummaryOfLoopLatency"); s;
             s = s->NextSiblingElement("SummaryOfLoopLatency"))
            for (const XMLElement* l = s->FirstChildElement(); l; l = l->NextSiblingElement())
                if (l->FirstChildElement()) m.loops.push_back(loop(l));
    }

    HlsLoopReport loop(const XMLElement* e) const {
        HlsLoopReport l;
        l.line = e->GetLineNum();
        const XMLElement* name = e->FirstChildElement("Name");
        l.name = name ? text_of(name) : detail::loop_name_of_element(e->Name());
        std::optional<std::uint64_t> depth;
        bool has_ii = false;
        for (const XMLElement* c = e->FirstChildElement(); c; c = c->NextSiblingElement()) {
            const std::string n = c->Name();
            if (n == "TripCount") {
                l.trip_count = range(c);
            } else if (n == "Latency") {
                l.latency = range(c);
            } else if (n == "IterationLatency") {
                const CycleRange r = range(c);
                l.iteration_latency = r.max;
                if (r.min != r.max) l.iteration_latency_range = r;
            } else if (n == "PipelineII") {
                has_ii = true;
                l.pipeline_ii = range(c).max;
            } else if (n == "PipelineDepth") {
                depth = range(c).max;
            } else if (!loop_fields().count(n) && c->FirstChildElement()) {
                l.loops.push_back(loop(c));
            }
        }
        // Vitis HLS module blocks give unpipelined loops a PipelineDepth equal to their
        // iteration latency; taking it only with an II keeps both readings of a loop alike.
        if (has_ii) l.pipeline_depth = depth;
        return l;
    }

    void resources(HlsModuleReport& m, const XMLElement* r) const {
        if (!r) return;
        m.lut = quantity(r->FirstChildElement("LUT"));
        m.ff = quantity(r->FirstChildElement("FF"));
        m.bram18 = quantity(r->FirstChildElement("BRAM_18K"));
        const XMLElement* dsp = r->FirstChildElement("DSP48E");
        m.dsp = quantity(dsp ? dsp : r->FirstChildElement("DSP"));
    }

    // Vitis HLS writes FlowTarget, DSP (not DSP48E) and per-module blocks; without them, a
    // version after 2020.1 (Vivado HLS's last) is Vitis HLS. "" when nothing in the file tells.
    static std::string tool_of(const XMLElement* profile, const std::string& version) {
        const XMLElement* res = find(profile, "AreaEstimates/Resources");
        if (find(profile, "ModuleInformation") || find(profile, "UserAssignments/FlowTarget") ||
            (res && res->FirstChildElement("DSP") && !res->FirstChildElement("DSP48E")))
            return "Vitis HLS";
        if (res && res->FirstChildElement("DSP48E")) return "Vivado HLS";
        int year = 0, minor = 0;
        if (std::sscanf(version.c_str(), "%d.%d", &year, &minor) == 2)
            return year > 2020 || (year == 2020 && minor >= 2) ? "Vitis HLS" : "Vivado HLS";
        return "";
    }

    const std::string& file_;
};

}  // namespace

std::vector<HlsModuleReport> read_csynth_modules(const std::string& path) {
    return read_unchanged(path, "report", [&] { return Reader(path).read(); });
}

std::vector<std::string> find_csynth_reports(const std::string& dir) {
    std::error_code ec;
    if (!fs::is_directory(dir, ec)) throw InputError(dir + ": not a directory (looking for csynth.xml reports)");
    std::vector<std::string> out;
    for (auto it = fs::recursive_directory_iterator(dir, fs::directory_options::follow_directory_symlink, ec);
         !ec && it != fs::recursive_directory_iterator(); it.increment(ec)) {
        if (!it->is_regular_file(ec)) continue;
        const std::string n = it->path().filename().string();
        const std::string suffix = "_csynth.xml";
        if (n == "csynth.xml" || (n.size() > suffix.size() && n.compare(n.size() - suffix.size(), suffix.size(), suffix) == 0))
            out.push_back(it->path().string());
    }
    if (ec) throw InputError(dir + ": " + ec.message());
    std::sort(out.begin(), out.end());
    return out;
}

}  // namespace hls4pc::io
