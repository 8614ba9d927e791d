// libFuzzer entry point of the vcd target (the body: fuzz/fuzz_targets.hpp).
#include "fuzz_targets.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
    return hls4pc::fuzz::vcd_target(data, size);
}
