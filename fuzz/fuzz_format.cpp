// libFuzzer entry point of the format target (the body: fuzz/fuzz_targets.hpp).
#include "fuzz_targets.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
    return hls4pc::fuzz::format_target(data, size);
}
