// Text files `run` writes besides its report (CSV, SVG), each atomically.
#pragma once

#include <string>

namespace hls4pc::app {

void write_text_file(const std::string& path, const std::string& text);

}  // namespace hls4pc::app
