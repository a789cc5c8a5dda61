# Benchmarks: our own harness. One executable per module, `bench_<module>`; run them with
# scripts/bench (Release build). They print tables and ratios and write bench_<module>.json.
add_library(ooe_bench_harness harness.cc)
target_include_directories(ooe_bench_harness PUBLIC ${PROJECT_SOURCE_DIR})

add_executable(bench_harness_selftest harness_selftest.cc)
target_link_libraries(bench_harness_selftest PRIVATE ooe_bench_harness)
