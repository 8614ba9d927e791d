#include "trace/vcd_writer.hpp"

#include <map>
#include <sstream>
#include <stdexcept>

#include "util/atomic_file.hpp"

namespace hls4pc::trace {

namespace {
std::string vcd_id(std::size_t n) {  // printable ASCII 33..126, shortest first
    std::string id;
    do {
        id += (char)(33 + n % 94);
        n /= 94;
    } while (n);
    return id;
}
std::string sanitize(const std::string& s) {
    std::string out = s;
    for (char& c : out)
        if (c == ' ' || c == ':' || c == '>' || c == '-' || c == '.') c = '_';
    return out;
}
std::string binary(std::uint64_t v, int bits) {
    std::string s;
    for (int b = bits - 1; b >= 0; --b) s += ((v >> b) & 1) ? '1' : '0';
    const auto first = s.find('1');
    return first == std::string::npos ? "0" : s.substr(first);
}
}  // namespace

VcdWriter::VcdWriter(std::uint64_t timescale_ps) : timescale_ps_(timescale_ps ? timescale_ps : 1) {}

int VcdWriter::add_var(const std::string& scope, const std::string& name, int bits) {
    if (!changes_.empty()) throw std::logic_error("VcdWriter: variables must be added before the first change");
    vars_.push_back(Var{scope, sanitize(name), vcd_id(vars_.size()), bits, 0, false});
    return (int)vars_.size() - 1;
}

void VcdWriter::change(std::uint64_t time, int var, std::uint64_t value) {
    Var& v = vars_[var];
    if (v.set && v.last == value) return;
    if (!changes_.empty() && time < changes_.back().time) throw std::logic_error("VcdWriter: time went backwards");
    v.last = value;
    v.set = true;
    changes_.push_back(Change{time, var, value});
}

std::string VcdWriter::text() const {
    std::ostringstream o;
    o << "$date hls4pc-sim $end\n$version hls4pc-sim pipeline trace $end\n";
    o << "$timescale " << timescale_ps_ << " ps $end\n";
    std::map<std::string, std::vector<int>> by_scope;
    for (std::size_t i = 0; i < vars_.size(); ++i) by_scope[vars_[i].scope].push_back((int)i);
    o << "$scope module pipeline $end\n";
    for (const auto& [scope, ids] : by_scope) {
        o << "$scope module " << sanitize(scope) << " $end\n";
        for (int i : ids)
            o << "$var wire " << vars_[i].bits << " " << vars_[i].id << " " << vars_[i].name << " $end\n";
        o << "$upscope $end\n";
    }
    o << "$upscope $end\n$enddefinitions $end\n";
    std::uint64_t t = ~0ull;
    for (const auto& c : changes_) {
        if (c.time != t) {
            o << "#" << c.time << "\n";
            t = c.time;
        }
        o << "b" << binary(c.value, vars_[c.var].bits) << " " << vars_[c.var].id << "\n";
    }
    return o.str();
}

void VcdWriter::write(const std::string& path) const {
    write_file_atomically(path, [this](std::ostream& o) { o << text(); });
}

}  // namespace hls4pc::trace
