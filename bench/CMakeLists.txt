# One executable per bench/*_bench.cpp (bench-<name>); each prints its figures on stdout.
# bench/run builds them all and runs them in turn.
file(GLOB HLS4PC_BENCH_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*_bench.cpp)
foreach(src ${HLS4PC_BENCH_SOURCES})
  get_filename_component(name ${src} NAME_WE)
  string(REGEX REPLACE "_bench$" "" name ${name})
  string(REPLACE "_" "-" name ${name})
  add_executable(bench-${name} ${src})
  target_link_libraries(bench-${name} PRIVATE hls4pc)
endforeach()
# bench-memory runs the CLI as a user does.
target_compile_definitions(bench-memory PRIVATE HLS4PC_CLI="$<TARGET_FILE:hls4pc-sim>")
add_dependencies(bench-memory hls4pc-sim)
