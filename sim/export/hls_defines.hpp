// The #define blocks of export-hls' config.h: one block a stage under its macro prefix,
// written by each kind's descriptor (sim/stages/<kind>.cpp, hls_defines).
#pragma once

#include <algorithm>
#include <sstream>
#include <string>

#include "fixed/format.hpp"

namespace hls4pc::hls {

// One block of #defines under a prefix, names padded into a column.
class Defines {
public:
    explicit Defines(std::ostringstream& out) : out_(out) {}
    void prefix(const std::string& p) { prefix_ = p.empty() ? "" : p + "_"; }
    template <typename T>
    void add(const std::string& name, const T& value, const std::string& comment = "") {
        std::ostringstream v;
        v << value;
        std::string line = "#define " + prefix_ + name;
        line.resize(std::max<std::size_t>(line.size() + 1, 44), ' ');
        line += v.str();
        if (!comment.empty()) {
            line.resize(std::max<std::size_t>(line.size() + 1, 60), ' ');
            line += "// " + comment;
        }
        out_ << line << "\n";
    }
    // NAME_BITS, NAME_INT, NAME_SIGNED, NAME_Q, NAME_O: ap_fixed<NAME_BITS, NAME_INT, NAME_Q, NAME_O>.
    void format(const std::string& name, const fx::Format& f) {
        add(name + "_BITS", f.width, f.str());
        add(name + "_INT", f.int_bits);
        add(name + "_SIGNED", f.is_signed ? 1 : 0);
        add(name + "_Q", fx::to_string(f.quant));
        add(name + "_O", fx::to_string(f.overflow));
    }

private:
    std::ostringstream& out_;
    std::string prefix_;
};

}  // namespace hls4pc::hls
