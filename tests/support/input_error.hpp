// The message of a bad-input error, for tests that call the library directly.
#pragma once

#include <string>

#include "util/error.hpp"

namespace testsupport {

// The message of the InputError `f` throws ("" if none).
template <class F>
std::string error_of(F&& f) {
    try {
        f();
    } catch (const hls4pc::InputError& e) {
        return e.what();
    }
    return "";
}

}  // namespace testsupport
