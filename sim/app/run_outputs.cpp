#include "app/run_outputs.hpp"

#include "util/atomic_file.hpp"

namespace hls4pc::app {

void write_text_file(const std::string& path, const std::string& text) {
    write_file_atomically(path, [&](std::ostream& o) { o << text; });
}

}  // namespace hls4pc::app
