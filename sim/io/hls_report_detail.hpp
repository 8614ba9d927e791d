// Pieces the HLS report reader, writer and cosim reader share (hls_report.hpp): the checks
// on one number, and the mapping between a loop's reported name and its element name.
#pragma once

#include <cstdint>
#include <optional>
#include <string>

namespace hls4pc::io::detail {

// No synthesis or simulation gets near this many cycles (or primitives): a count above it
// is a corrupt file, not a design.
constexpr double kAbsurd = 1e15;

// One count of cycles: "undef" (csynth) and "NA" (cosim) are unknown. InputError at `where`
// ("file:line: element") for text that is not a whole, non-negative, sane number.
std::optional<std::uint64_t> parse_cycles(const std::string& text, const std::string& where);

// A non-negative quantity that may have a fraction (a clock period, a resource count).
std::optional<double> parse_quantity(const std::string& text, const std::string& where);

// The tools name an unlabelled loop "Loop 1" / "Loop 1.1" but, as an element name cannot
// hold a space, spell its element <Loop1> / <Loop1.1>; labels are their own element name.
std::string loop_name_of_element(const std::string& element);
std::string loop_element_of_name(const std::string& name);  // "" when it cannot be an element

}  // namespace hls4pc::io::detail
