// The static files of an exported HLS project (export-hls --project): glue.hpp, the C-sim
// hls_stream.h, the stream tap, the testbench's main — kept as files in
// sim/export/project_files/ and built into the binary (cmake/embed_project_files.cmake).
#pragma once

#include <string>
#include <vector>

namespace hls4pc::hls {

struct ProjectFile {
    std::string name;  // its name in sim/export/project_files
    std::string text;
};

const std::vector<ProjectFile>& project_files();
// std::logic_error when there is no such file (a programming error).
const std::string& project_file(const std::string& name);

}  // namespace hls4pc::hls
