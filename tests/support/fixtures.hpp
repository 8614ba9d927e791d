// The hand-written report fixtures of tests/io/fixtures (Vivado, FINN and csynth layouts).
#pragma once

#include <string>

namespace testsupport {

inline std::string io_fixture(const std::string& name) {
    return std::string(HLS4PC_SOURCE_DIR) + "/tests/io/fixtures/" + name;
}

}  // namespace testsupport
