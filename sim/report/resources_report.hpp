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

// {"lut": .., "ff": .., "bram18": .., "lutram": .., "dsp": ..}
nlohmann::json quantities_json(const resources::Resources& r);

// "resources": {total, device, utilisation, over, over_safe, stages[], fifos[], roofline, published}
nlohmann::json resources_json(const ResourceReport& r);
void print_resources(std::ostream& out, const ResourceReport& r, bool per_stage);

}  // namespace hls4pc::report
