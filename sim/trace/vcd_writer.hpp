// A VCD (IEEE 1364-2005 section 18, value change dump) trace for GTKWave: integer variables
// in scopes, value changes recorded in cycles in time order, written atomically at the end.
//
// What the file holds (docs/pipeline.md, "--vcd"): $date (when the writer was made, UTC),
// $version (hls4pc-sim and its version), a legal $timescale (1, 10 or 100 of s..fs), the
// caller's $comment lines, $dumpvars at #0 with every variable's value, then at most one
// value per variable per timestamp (the last one recorded at that time wins; a value equal
// to the one already shown is not written), and a last timestamp at end().
//
// The time unit: the largest legal timescale that divides the clock period (rounded to a
// fs) — the period itself at 100 MHz (10 ns), so a time step is a cycle; otherwise a cycle
// is units_per_cycle() units (200 MHz: 1 ns, 5 units). With a clock (`with_clock`) a 1-bit
// `clk` in the top scope rises at each cycle's start and falls half a period later, so the
// unit must divide the half period too (100 MHz: 1 ns, 10 units a cycle, falling at 5): two
// value changes and two timestamps a cycle, which is why it is optional.
#pragma once

#include <cstdint>
#include <ctime>
#include <ostream>
#include <string>
#include <vector>

namespace hls4pc::trace {

class VcdWriter {
public:
    // Throws std::invalid_argument unless 0 < clock_mhz and the period is at least 2 fs.
    explicit VcdWriter(double clock_mhz, bool with_clock = false);
    // A `bits`-wide (1..64) variable named `name` (characters other than letters, digits
    // and '_' become '_'; a name taken in its scope gets a suffix) in scope `scope`, under
    // the top scope "pipeline"; `initial` is its value at time 0 unless a change at 0 says
    // otherwise. Only before the first change.
    int add_var(const std::string& scope, const std::string& name, int bits, std::uint64_t initial = 0);
    // A $comment of the header (it must not contain "$end").
    void comment(const std::string& text);
    // Records `value` of `var` at cycle `cycle`; a variable's cycles must not decrease (the
    // variables' changes may interleave out of order: they are sorted when written). A
    // repeat of the variable's last value is dropped; several changes of a variable at one
    // cycle: the last one wins.
    void change(std::uint64_t cycle, int var, std::uint64_t value);
    // The run's end: a last timestamp at `cycle` (and the clock up to it), so a viewer shows
    // the whole run. Not before a change.
    void end(std::uint64_t cycle);

    void write(std::ostream& o) const;
    std::string text() const;
    void write(const std::string& path) const;  // atomic

    std::size_t changes() const { return changes_.size(); }  // recorded, before merging
    const std::string& timescale() const { return timescale_; }  // e.g. "10 ns"
    std::uint64_t units_per_cycle() const { return units_per_cycle_; }
    bool with_clock() const { return with_clock_; }
    static std::string version();  // "hls4pc-sim <version>", as `hls4pc-sim --version`

private:
    struct Var {
        std::string scope, name, id;
        int bits;
        std::uint64_t initial, last, last_cycle;
    };
    struct Change {
        std::uint64_t cycle;
        int var;
        std::uint64_t value;
    };
    std::string timescale_;
    std::uint64_t units_per_cycle_ = 1, half_units_ = 0;  // half_units_: clk's falling edge
    bool with_clock_;
    std::time_t created_;
    std::vector<std::string> comments_;
    std::vector<Var> vars_;
    // Sorted by cycle (stably: a variable's changes at a cycle keep their order) when first
    // written out of order: in place, as a trace can hold tens of millions.
    mutable std::vector<Change> changes_;
    mutable bool in_order_ = true;
    std::uint64_t max_cycle_ = 0, end_cycle_ = 0;
};

}  // namespace hls4pc::trace
