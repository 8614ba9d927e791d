// A VCD (IEEE 1364 value change dump) trace for GTKWave: integer variables in scopes,
// value changes recorded in time order, written atomically at the end.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

namespace hls4pc::trace {

class VcdWriter {
public:
    // `timescale_ps`: the length of one time unit (the clock period, rounded to a ps).
    explicit VcdWriter(std::uint64_t timescale_ps);
    // A `bits`-wide variable named `name` in scope `scope` ("." separates nested scopes).
    int add_var(const std::string& scope, const std::string& name, int bits);
    // Records `value` at `time` (units); times must not decrease. Repeats are dropped.
    void change(std::uint64_t time, int var, std::uint64_t value);
    std::string text() const;
    void write(const std::string& path) const;  // atomic
    std::size_t changes() const { return changes_.size(); }

private:
    struct Var {
        std::string scope, name, id;
        int bits;
        std::uint64_t last;
        bool set;
    };
    struct Change {
        std::uint64_t time;
        int var;
        std::uint64_t value;
    };
    std::uint64_t timescale_ps_;
    std::vector<Var> vars_;
    std::vector<Change> changes_;
};

}  // namespace hls4pc::trace
