# Benchmarks: our own harness (harness.h). Each bench/bench_<name>.cc becomes an executable
# `bench_<name>` (Release build); scripts/bench runs them. They print tables and ratios and write
# bench_<name>.json.
add_library(ooe_bench_harness harness.cc)
target_include_directories(ooe_bench_harness PUBLIC ${PROJECT_BINARY_DIR}/include)
target_link_libraries(ooe_bench_harness PUBLIC ooe::common)

add_executable(bench_harness_selftest harness_selftest.cc)
target_link_libraries(bench_harness_selftest PRIVATE ooe_bench_harness)

file(GLOB OOE_BENCH_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/bench_*.cc)
foreach(src ${OOE_BENCH_SOURCES})
  get_filename_component(name ${src} NAME_WE)
  add_executable(${name} ${src})
  target_link_libraries(${name} PRIVATE ooe_bench_harness ooe::runner)
  target_compile_definitions(${name} PRIVATE OOE_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
  if(TARGET octomap)
    target_link_libraries(${name} PRIVATE octomap)
  endif()
endforeach()
