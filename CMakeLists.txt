cmake_minimum_required(VERSION 3.25)
project(hls4pc_sim VERSION 0.1.0 LANGUAGES C CXX)  # C: FindHDF5 needs it (docs/dependencies.md)

set(CMAKE_CXX_STANDARD 17)  # Debian's libsystemc exports only the C++17 ABI
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
if(NOT CMAKE_BUILD_TYPE)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()
set(HLS4PC_MARCH "x86-64-v3" CACHE STRING "value for -march (empty: compiler default)")
option(HLS4PC_SANITIZE "build with -fsanitize=address,undefined" OFF)
option(HLS4PC_BUILD_TESTS "build the Catch2 test suite" ON)
option(HLS4PC_BUILD_BENCH "build the benchmarks in bench/ (bench/run runs them)" ON)
option(HLS4PC_FUZZ "build only the libFuzzer targets in fuzz/ (needs clang; fuzz/run.sh, docs/robustness.md)" OFF)

find_package(PkgConfig REQUIRED)
pkg_check_modules(SYSTEMC REQUIRED IMPORTED_TARGET systemc)  # SystemC ships only a .pc file
pkg_check_modules(TINYXML2 REQUIRED IMPORTED_TARGET tinyxml2)  # Debian's has no CMake config
find_package(Eigen3 3.3 REQUIRED NO_MODULE)
find_package(spdlog REQUIRED)
find_package(HDF5 REQUIRED COMPONENTS C CXX)
find_package(nlohmann_json 3 REQUIRED)
find_package(yaml-cpp REQUIRED)
find_package(CLI11 REQUIRED)

add_compile_options(-Wall -Wextra -Wno-unused-parameter)
if(HLS4PC_MARCH)
  add_compile_options(-march=${HLS4PC_MARCH})
endif()
if(HLS4PC_SANITIZE)  # the sanitizer suite of CI (docs/robustness.md)
  # -O1 (after the build type's -O3 on the command line, so it wins): half the compile time
  # of -O3 under ASan, which is most of the sanitizer job's time in CI.
  add_compile_options(-O1 -fsanitize=address,undefined -fno-omit-frame-pointer -fno-sanitize-recover=undefined)
  add_link_options(-fsanitize=address,undefined)
  if(CMAKE_CXX_COMPILER_ID STREQUAL "Clang")
    # clang links ASan's runtime into the executable by default, where sim/util/asan_systemc.cpp
    # could not stand in front of its __sanitizer_start_switch_fiber; its shared runtime is
    # looked up as gcc's libasan is (RTLD_NEXT), and found through the rpath.
    execute_process(COMMAND ${CMAKE_CXX_COMPILER} -print-file-name=libclang_rt.asan-x86_64.so
                    OUTPUT_VARIABLE HLS4PC_CLANG_ASAN_SO OUTPUT_STRIP_TRAILING_WHITESPACE)
    get_filename_component(HLS4PC_CLANG_RT_DIR "${HLS4PC_CLANG_ASAN_SO}" DIRECTORY)
    add_link_options(-shared-libasan -Wl,-rpath,${HLS4PC_CLANG_RT_DIR})
  endif()
endif()

if(HLS4PC_FUZZ)  # a separate clang build of the readers and the fuzz targets only
  add_subdirectory(fuzz)
  return()
endif()

# The library: everything in sim/ except the CLI front end.
file(GLOB_RECURSE HLS4PC_LIB_SOURCES CONFIGURE_DEPENDS ${CMAKE_SOURCE_DIR}/sim/*.cpp)
list(FILTER HLS4PC_LIB_SOURCES EXCLUDE REGEX "/sim/app/")
list(FILTER HLS4PC_LIB_SOURCES EXCLUDE REGEX "/sim/util/asan_systemc.cpp$")  # executables only, below
# The static files of an exported HLS project, as text in the binary (export-hls --project).
file(GLOB HLS4PC_PROJECT_FILES CONFIGURE_DEPENDS ${CMAKE_SOURCE_DIR}/sim/export/project_files/*)
set(HLS4PC_PROJECT_FILES_CPP ${CMAKE_BINARY_DIR}/generated/project_files.cpp)
add_custom_command(OUTPUT ${HLS4PC_PROJECT_FILES_CPP}
                   COMMAND ${CMAKE_COMMAND} -DSRC_DIR=${CMAKE_SOURCE_DIR}/sim/export/project_files
                           -DOUT=${HLS4PC_PROJECT_FILES_CPP} -P ${CMAKE_SOURCE_DIR}/cmake/embed_project_files.cmake
                   DEPENDS ${HLS4PC_PROJECT_FILES} ${CMAKE_SOURCE_DIR}/cmake/embed_project_files.cmake
                   COMMENT "sim/export/project_files -> project_files.cpp")
list(APPEND HLS4PC_LIB_SOURCES ${HLS4PC_PROJECT_FILES_CPP})
add_library(hls4pc STATIC ${HLS4PC_LIB_SOURCES})
# The VCD trace's $version names the version, as --version does (sim/trace/vcd_writer.cpp).
set_source_files_properties(${CMAKE_SOURCE_DIR}/sim/trace/vcd_writer.cpp PROPERTIES
                            COMPILE_DEFINITIONS "HLS4PC_VERSION=\"${PROJECT_VERSION}\"")
target_include_directories(hls4pc PUBLIC ${CMAKE_SOURCE_DIR}/sim)
target_compile_definitions(hls4pc PUBLIC SC_INCLUDE_FX HLS4PC_SOURCE_DIR="${CMAKE_SOURCE_DIR}")
target_link_libraries(hls4pc PUBLIC PkgConfig::SYSTEMC Eigen3::Eigen spdlog::spdlog
                      hdf5::hdf5_cpp hdf5::hdf5 nlohmann_json::nlohmann_json yaml-cpp CLI11::CLI11)
target_link_libraries(hls4pc PRIVATE PkgConfig::TINYXML2)  # only sim/io/hls_report*.cpp see it

file(GLOB_RECURSE HLS4PC_APP_SOURCES CONFIGURE_DEPENDS ${CMAKE_SOURCE_DIR}/sim/app/*.cpp)
add_executable(hls4pc-sim ${HLS4PC_APP_SOURCES})
target_compile_definitions(hls4pc-sim PRIVATE HLS4PC_VERSION="${PROJECT_VERSION}")
target_link_libraries(hls4pc-sim PRIVATE hls4pc)
include(cmake/compile_time.cmake)
hls4pc_compile_time(hls4pc)
hls4pc_compile_time(hls4pc-sim <CLI/CLI.hpp>)
# docs/stages/<kind>.md's generated sections, from the descriptors (a test fails when they drift).
add_custom_target(docs-stages COMMAND hls4pc-sim info --write-docs ${CMAKE_SOURCE_DIR}/docs/stages
                  DEPENDS hls4pc-sim COMMENT "docs/stages: the generated sections from sim/stages/")

if(HLS4PC_BUILD_BENCH)
  add_subdirectory(bench)
endif()

if(HLS4PC_BUILD_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()

# Sanitizer builds: SystemC 2.3.4 tells ASan its coroutine stack switches but names the main
# coroutine's stack (NULL, 0); sim/util/asan_systemc.cpp corrects that. It must be part of
# each executable (not the static library) so that libsystemc's weak reference binds to it.
if(HLS4PC_SANITIZE)
  foreach(exe hls4pc-sim hls4pc-tests)
    if(TARGET ${exe})
      target_sources(${exe} PRIVATE ${CMAKE_SOURCE_DIR}/sim/util/asan_systemc.cpp)
      target_link_libraries(${exe} PRIVATE ${CMAKE_DL_LIBS})
    endif()
  endforeach()
endif()
