// Resource estimates in reports: per stage and FIFO, the total against the device (over
// 100% and over the safe fraction marked), the device roofline, and the published figures
// beside them when the hardware config has some (docs/resources.md).
#pragma once

#include <nlohmann/json.hpp>

#include <map>
#include <ostream>

#include "resources/resource_estimate.hpp"

namespace hls4pc::report {

struct ResourceReport {
    resources::ResourceEstimate estimate;
    resources::Roofline roofline;
    double samples_per_second = 0;  // this folding's, for "how far from the roofline"
    std::map<std::string, double> published;
};

// Counts in whole units: {"lut", "ff", "lutram", "dsp" rounded; "bram18" in whole RAMB18s
// (rounded up), "bram36": the RAMB36 tiles they take, ceil(bram18 / 2)}.
nlohmann::json counts_json(const resources::Resources& r);
// Fractions (utilisation) as they are, the same keys; "bram36" = "bram18"'s fraction.
nlohmann::json fractions_json(const resources::Resources& r);
// One count as printed and written: a whole number (BRAM18 rounded up: whole blocks).
long long whole(double v, bool bram = false);

// "resources": {total, device, utilisation, over, over_safe, stages[], fifos[], roofline, published}
nlohmann::json resources_json(const ResourceReport& r);
void print_resources(std::ostream& out, const ResourceReport& r, bool per_stage);

}  // namespace hls4pc::report
