#include "check/rtl_trace_map.hpp"

#include <set>
#include <sstream>

#include "io/yaml_config.hpp"
#include "util/error.hpp"

namespace hls4pc::check {

RtlTraceMap read_rtl_trace_map(const std::string& path) {
    io::ConfigNode root = io::ConfigNode::load(path);
    RtlTraceMap m;
    m.file = path;
    m.clock = root.text("clock");
    m.clock_where = root.where("clock");
    m.reset = root.text("reset", "");
    m.reset_where = root.where("reset");
    m.reset_active_high = root.choice("reset_active", "high", {"high", "low"}) == "high";
    io::ConfigNode list = root.child("streams");
    std::set<std::string> names;
    for (io::ConfigNode& s : list.items()) {
        RtlStreamSignals r;
        r.where = s.where();
        r.name = s.text("name");
        r.tdata = s.text("tdata");
        r.tvalid = s.text("tvalid");
        r.tready = s.text("tready", "");
        r.tlast = s.text("tlast", "");
        if (!names.insert(r.name).second) s.fail("name", r.name, "a stream named once in the map");
        s.reject_unknown_keys();
        m.streams.push_back(std::move(r));
    }
    if (m.streams.empty()) root.fail("streams", "[]", "at least one stream");
    root.reject_unknown_keys();
    return m;
}

std::string rtl_trace_map_text(const RtlTraceMap& m, const std::string& comment) {
    std::ostringstream o;
    std::istringstream lines(comment);
    for (std::string line; std::getline(lines, line);) o << "# " << line << "\n";
    o << "clock: " << m.clock << "\n";
    if (!m.reset.empty()) o << "reset: " << m.reset << "\nreset_active: " << (m.reset_active_high ? "high" : "low") << "\n";
    o << "streams:\n";
    for (const auto& s : m.streams) {
        o << "  - name: " << s.name << "\n    tdata: " << s.tdata << "\n    tvalid: " << s.tvalid << "\n";
        if (!s.tready.empty()) o << "    tready: " << s.tready << "\n";
        if (!s.tlast.empty()) o << "    tlast: " << s.tlast << "\n";
    }
    return o.str();
}

}  // namespace hls4pc::check
