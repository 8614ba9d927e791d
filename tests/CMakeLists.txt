find_package(Catch2 2 REQUIRED)
include(Catch)

# One test binary; golden models (tests/golden) use SystemC's sc_fixed and never call the
# code under test. ctest runs every TEST_CASE in its own process (one SystemC simulation
# per process, see docs/testing.md).
file(GLOB_RECURSE HLS4PC_TEST_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
list(FILTER HLS4PC_TEST_SOURCES EXCLUDE REGEX "/tests/shims/")  # preloaded modules, below
add_executable(hls4pc-tests ${HLS4PC_TEST_SOURCES})
target_include_directories(hls4pc-tests PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(hls4pc-tests PRIVATE hls4pc Catch2::Catch2WithMain)
target_compile_definitions(hls4pc-tests PRIVATE
  HLS4PC_SIM_EXE="$<TARGET_FILE:hls4pc-sim>"
  HLS4PC_SHARED_DIR="${CMAKE_SOURCE_DIR}/../shared")
add_dependencies(hls4pc-tests hls4pc-sim)
# The fault-injection shim the CLI runs under (LD_PRELOAD) in write_fault_cli_test.cpp: its
# own module, uninstrumented (it sits in front of ASan's interceptors, which stay in place).
add_library(hls4pc-write-fault MODULE shims/write_fault.cpp)
target_compile_options(hls4pc-write-fault PRIVATE -fno-sanitize=all)
target_link_libraries(hls4pc-write-fault PRIVATE ${CMAKE_DL_LIBS})
add_dependencies(hls4pc-tests hls4pc-write-fault)
target_compile_definitions(hls4pc-tests PRIVATE HLS4PC_WRITE_FAULT_SHIM="$<TARGET_FILE:hls4pc-write-fault>")
# Its counterpart for inputs that change while read (input_change_cli_test.cpp).
add_library(hls4pc-read-fault MODULE shims/read_fault.cpp)
target_compile_options(hls4pc-read-fault PRIVATE -fno-sanitize=all)
target_link_libraries(hls4pc-read-fault PRIVATE ${CMAKE_DL_LIBS})
add_dependencies(hls4pc-tests hls4pc-read-fault)
target_compile_definitions(hls4pc-tests PRIVATE HLS4PC_READ_FAULT_SHIM="$<TARGET_FILE:hls4pc-read-fault>")
hls4pc_compile_time(hls4pc-tests <catch2/catch.hpp>)
if(HLS4PC_SANITIZE)
  # The sanitizer suite checks the library and the CLI, which keep ASan and UBSan; the test
  # sources themselves get ASan only. UBSan's instrumentation is most of a test file's
  # compile time (stage_models_test.cpp: 13 s with both, 7 s with ASan alone), and the
  # sanitizer build is most of CI's robustness step (docs/robustness.md, "CI time").
  target_compile_options(hls4pc-tests PRIVATE -fno-sanitize=undefined)
endif()
catch_discover_tests(hls4pc-tests
  PROPERTIES ENVIRONMENT "SYSTEMC_DISABLE_COPYRIGHT_MESSAGE=1" TIMEOUT 600)
# The RTL test design of crosscheck --rtl-vcd (tests/rtl): its Verilator harness in two
# variants, built when Debian's verilator is installed; the tests that run it skip without.
find_program(HLS4PC_VERILATOR verilator)
if(HLS4PC_VERILATOR)
  set(rtl_sources ${CMAKE_CURRENT_SOURCE_DIR}/rtl/relu_dwc_top.v ${CMAKE_CURRENT_SOURCE_DIR}/rtl/relu_simd.v
                  ${CMAKE_CURRENT_SOURCE_DIR}/rtl/axis_dwc.v ${CMAKE_CURRENT_SOURCE_DIR}/rtl/relu_dwc_harness.cc
                  ${CMAKE_CURRENT_SOURCE_DIR}/rtl/build.sh)
  set(rtl_harnesses)
  foreach(variant plain bubble)
    set(bubble 0)
    if(variant STREQUAL "bubble")
      set(bubble 1)
    endif()
    set(exe ${CMAKE_CURRENT_BINARY_DIR}/rtl/${variant}/relu_dwc_harness)
    # Verilator's own make compiles with g++ whatever the project's compiler (the sanitizer
    # build's clang would need its runtime in the harness).
    add_custom_command(OUTPUT ${exe}
      COMMAND ${CMAKE_COMMAND} -E env CXX=g++ CXXFLAGS= LDFLAGS= sh ${CMAKE_CURRENT_SOURCE_DIR}/rtl/build.sh
              ${CMAKE_CURRENT_BINARY_DIR}/rtl/${variant} ${bubble}
      DEPENDS ${rtl_sources}
      COMMENT "verilator: tests/rtl relu_dwc_top (BUBBLE=${bubble})")
    list(APPEND rtl_harnesses ${exe})
  endforeach()
  add_custom_target(rtl-harness DEPENDS ${rtl_harnesses})
  add_dependencies(hls4pc-tests rtl-harness)
  target_compile_definitions(hls4pc-tests PRIVATE HLS4PC_RTL_HARNESS_DIR="${CMAKE_CURRENT_BINARY_DIR}/rtl")
endif()
# The same design under Icarus Verilog (another writer of VCD): tests/rtl/relu_dwc_tb.v.
find_program(HLS4PC_IVERILOG iverilog)
find_program(HLS4PC_VVP vvp)
if(HLS4PC_IVERILOG AND HLS4PC_VVP)
  set(icarus_sources ${CMAKE_CURRENT_SOURCE_DIR}/rtl/relu_dwc_tb.v ${CMAKE_CURRENT_SOURCE_DIR}/rtl/relu_dwc_top.v
                     ${CMAKE_CURRENT_SOURCE_DIR}/rtl/relu_simd.v ${CMAKE_CURRENT_SOURCE_DIR}/rtl/axis_dwc.v)
  set(icarus_vvp ${CMAKE_CURRENT_BINARY_DIR}/rtl/relu_dwc_tb.vvp)
  add_custom_command(OUTPUT ${icarus_vvp}
    COMMAND ${CMAKE_COMMAND} -E make_directory ${CMAKE_CURRENT_BINARY_DIR}/rtl
    COMMAND ${HLS4PC_IVERILOG} -g2012 -o ${icarus_vvp} ${icarus_sources}
    DEPENDS ${icarus_sources}
    COMMENT "iverilog: tests/rtl relu_dwc_tb")
  add_custom_target(rtl-icarus DEPENDS ${icarus_vvp})
  add_dependencies(hls4pc-tests rtl-icarus)
  target_compile_definitions(hls4pc-tests PRIVATE HLS4PC_RTL_ICARUS_VVP="${HLS4PC_VVP} -n ${icarus_vvp}")
endif()
