# libFuzzer targets (docs/robustness.md): the readers they exercise, compiled with clang's
# coverage instrumentation and ASan + UBSan, and one binary per target. Configure with
#   CC=clang CXX=clang++ cmake -S . -B build-fuzz -DHLS4PC_FUZZ=ON
# (fuzz/run.sh does it) — this build makes nothing but these targets.
if(NOT CMAKE_CXX_COMPILER_ID MATCHES "Clang")
  message(FATAL_ERROR "HLS4PC_FUZZ needs clang for libFuzzer: "
                      "CC=clang CXX=clang++ cmake -S . -B build-fuzz -DHLS4PC_FUZZ=ON")
endif()

set(HLS4PC_FUZZ_FLAGS -fsanitize=fuzzer-no-link,address,undefined -fno-sanitize-recover=undefined
    -fno-omit-frame-pointer -g)
add_library(hls4pc-fuzzlib STATIC
  ${CMAKE_SOURCE_DIR}/sim/fixed/format.cpp
  ${CMAKE_SOURCE_DIR}/sim/fixed/packed_stream.cpp
  ${CMAKE_SOURCE_DIR}/sim/fixed/hex_dump.cpp
  ${CMAKE_SOURCE_DIR}/sim/util/atomic_file.cpp
  ${CMAKE_SOURCE_DIR}/sim/util/interrupt_cleanup.cpp
  ${CMAKE_SOURCE_DIR}/sim/io/yaml_config.cpp
  ${CMAKE_SOURCE_DIR}/sim/io/dataset.cpp
  ${CMAKE_SOURCE_DIR}/sim/io/hdf5_errors.cpp
  ${CMAKE_SOURCE_DIR}/sim/io/hls_report.cpp
  ${CMAKE_SOURCE_DIR}/sim/io/hls_cosim_report.cpp
  ${CMAKE_SOURCE_DIR}/sim/io/hls_report_writer.cpp
  ${CMAKE_SOURCE_DIR}/sim/io/utilization_report.cpp
  ${CMAKE_SOURCE_DIR}/sim/io/finn_report.cpp
  ${CMAKE_SOURCE_DIR}/sim/io/vcd_reader.cpp
  ${CMAKE_SOURCE_DIR}/sim/util/file_stamp.cpp
  ${CMAKE_SOURCE_DIR}/sim/graph/model_spec.cpp
  ${CMAKE_SOURCE_DIR}/sim/graph/hw_spec.cpp
  ${CMAKE_SOURCE_DIR}/sim/graph/schedule.cpp
  ${CMAKE_SOURCE_DIR}/sim/kernels/lfsr.cpp)
target_include_directories(hls4pc-fuzzlib PUBLIC ${CMAKE_SOURCE_DIR}/sim)
target_compile_definitions(hls4pc-fuzzlib PUBLIC HLS4PC_SOURCE_DIR="${CMAKE_SOURCE_DIR}")
target_compile_options(hls4pc-fuzzlib PUBLIC ${HLS4PC_FUZZ_FLAGS})
target_link_libraries(hls4pc-fuzzlib PUBLIC hdf5::hdf5_cpp hdf5::hdf5 yaml-cpp nlohmann_json::nlohmann_json
                      PkgConfig::TINYXML2)

foreach(target hex_dump format config dataset reports vcd)
  add_executable(fuzz_${target} ${CMAKE_CURRENT_SOURCE_DIR}/fuzz_${target}.cpp)
  target_link_libraries(fuzz_${target} PRIVATE hls4pc-fuzzlib)
  target_link_options(fuzz_${target} PRIVATE -fsanitize=fuzzer,address,undefined)
endforeach()
