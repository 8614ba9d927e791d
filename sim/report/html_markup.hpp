// What the HTML report's sections share: escaping, numbers people read at a glance, and the
// colours of the stage states. The report is static markup (inline CSS and SVG, no script):
// it renders in any browser, offline, and in a mail client's viewer.
#pragma once

#include <nlohmann/json.hpp>

#include <cstdint>
#include <string>

#include "report/text_layout.hpp"

namespace hls4pc::report::html {

std::string escape(const std::string& s);  // text and attribute values
using report::grouped;  // 556547 -> "556,547" (text_layout.hpp)
std::string percent(double fraction, int decimals = 1);
// The report's count j[key]; 0 when absent or not a number (a functional run has no cycles).
inline std::uint64_t count_or_zero(const nlohmann::json& j, const char* key) {
    const auto it = j.find(key);
    return it != j.end() && it->is_number() ? it->get<std::uint64_t>() : 0;
}

// The stage states' colours, the same in the graph, the legend and the tables.
inline constexpr const char* kBusyColor = "#2e9d4e";
inline constexpr const char* kStallInColor = "#f0a030";
inline constexpr const char* kStallOutColor = "#d64040";
inline constexpr const char* kIdleColor = "#c8c8c8";
// Frames of a Gantt chart, in turn.
const char* frame_color(std::size_t frame);

}  // namespace hls4pc::report::html
