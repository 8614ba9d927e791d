// The HTML report's tables and matrices: resources against the device, accuracy per class
// and the confusion matrix, the stages whose schedule is slower than the ideal, a precision
// sweep. Each writes one <h2> section from its part of the JSON report.
#pragma once

#include <nlohmann/json.hpp>

#include <ostream>

namespace hls4pc::report::html {

void resources_section(std::ostream& o, const nlohmann::json& resources);
void accuracy_section(std::ostream& o, const nlohmann::json& accuracy);
void schedule_section(std::ostream& o, const nlohmann::json& report);  // nothing when every stage is ideal
void precision_section(std::ostream& o, const nlohmann::json& sweep);

}  // namespace hls4pc::report::html
