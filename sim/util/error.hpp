// Errors a user can act on. Every reader and validator throws InputError with the place
// (file and line, or config key), the offending value and what was expected; the CLI maps
// it to exit code 2. Anything else escaping is a bug in the simulator (exit 3).
#pragma once

#include <stdexcept>
#include <string>

namespace hls4pc {

class InputError : public std::runtime_error {
public:
    explicit InputError(const std::string& message) : std::runtime_error(message) {}
};

// "where: value 'v' — expected ..." in one consistent shape.
inline std::string describe_bad_value(const std::string& where, const std::string& value,
                                      const std::string& expected) {
    return where + ": got '" + value + "', expected " + expected;
}

[[noreturn]] inline void throw_bad_value(const std::string& where, const std::string& value,
                                         const std::string& expected) {
    throw InputError(describe_bad_value(where, value, expected));
}

}  // namespace hls4pc
