# Compile time: most of CI's 30 minutes is spent compiling, twice (docs/robustness.md,
# "CI time"). Two measures, each with an option to turn it off:
#
# HLS4PC_UNITY: each target is compiled in batches of 6 sources (CMake's unity build), so the
# third-party headers (CLI11, nlohmann/json, spdlog with fmt, Catch2, SystemC) are parsed and
# their inline code generated once a batch instead of once a file. The Release build took
# 10.0 min with neither measure and 5.6 min with both (2-core EPYC, Ninja, -j2). The sources
# must then not define the same name in two anonymous namespaces: shared helpers live in
# one header (tests/support/, sim/util/). HLS4PC_UNITY=OFF compiles file by file, which also
# checks that every file includes what it uses.
#
# HLS4PC_PCH: those headers precompiled once a target (6% of the build alone).
option(HLS4PC_UNITY "compile each target in batches of sources (CMake unity build)" ON)
option(HLS4PC_PCH "precompile the common third-party headers of each target" ON)

set(HLS4PC_PCH_COMMON
  <algorithm> <cstdint> <filesystem> <fstream> <functional> <map> <memory> <optional>
  <sstream> <string> <vector> <nlohmann/json.hpp> <spdlog/spdlog.h>)

# hls4pc_compile_time(target [extra headers to precompile...])
function(hls4pc_compile_time target)
  if(HLS4PC_PCH)
    target_precompile_headers(${target} PRIVATE ${HLS4PC_PCH_COMMON} ${ARGN})
  endif()
  if(HLS4PC_UNITY)
    set_target_properties(${target} PROPERTIES UNITY_BUILD ON UNITY_BUILD_BATCH_SIZE 6)
  endif()
endfunction()
