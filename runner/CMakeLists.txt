add_library(ooe_runner
  cli/args.cc
  provenance.cc
  io.cc
  sweep.cc
  sweep_plan.cc
  trial.cc)
add_library(ooe::runner ALIAS ooe_runner)
target_link_libraries(ooe_runner PUBLIC ooe::scenarios ooe::analysis ooe::sim ooe::detection
                      ooe::mapping ooe::planners ooe::common nlohmann_json::nlohmann_json)
# Build tree only: the installed ooe_version.h lies beside the runner headers (OoeInstall.cmake).
target_include_directories(ooe_runner PUBLIC $<BUILD_INTERFACE:${PROJECT_BINARY_DIR}/generated>)
add_dependencies(ooe_runner ooe_version_header)

# The `ooe` command: one file per subcommand under cli/, each registering itself.
file(GLOB OOE_COMMAND_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/cli/cmd_*.cc)
add_executable(ooe cli/main.cc ${OOE_COMMAND_SOURCES})
target_link_libraries(ooe PRIVATE ooe::runner)
set_target_properties(ooe PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR})

ooe_add_tests(runner ooe::runner
  tests/args_test.cc
  tests/sweep_test.cc
  tests/trial_test.cc
  tests/object_term_test.cc
  tests/hog_test.cc
  tests/results_doc_test.cc)

# CI's regression check: a small seeded sweep compared with results/baselines/ci_small_maze.json.
if(OOE_BUILD_TESTS)
  add_test(NAME runner.cli.ci_regression
           COMMAND ${PROJECT_SOURCE_DIR}/scripts/ci_regress $<TARGET_FILE:ooe>
                   ${PROJECT_BINARY_DIR}/ci_regression)
  set_tests_properties(runner.cli.ci_regression PROPERTIES TIMEOUT 900 RUN_SERIAL TRUE)
  add_test(NAME runner.cli.merge_incomplete
           COMMAND sh ${CMAKE_CURRENT_SOURCE_DIR}/tests/cli_merge_test.sh $<TARGET_FILE:ooe>
                   ${PROJECT_SOURCE_DIR})
  add_test(NAME runner.cli.unwritable_output
           COMMAND sh ${CMAKE_CURRENT_SOURCE_DIR}/tests/cli_output_test.sh $<TARGET_FILE:ooe>
                   ${PROJECT_SOURCE_DIR})
  add_test(NAME runner.cli.variants
           COMMAND sh ${CMAKE_CURRENT_SOURCE_DIR}/tests/cli_variants_test.sh $<TARGET_FILE:ooe>
                   ${PROJECT_SOURCE_DIR})
  # A real one-node Slurm on localhost (scripts/slurm_local; needs root and the slurm/munge packages,
  # skipped without): a 2-task job array of --shard auto, merged and compared with the unsharded sweep.
  add_test(NAME runner.cli.slurm_array
           COMMAND sh ${CMAKE_CURRENT_SOURCE_DIR}/tests/cli_slurm_test.sh $<TARGET_FILE:ooe>
                   ${PROJECT_SOURCE_DIR})
  set_tests_properties(runner.cli.slurm_array PROPERTIES SKIP_RETURN_CODE 77 TIMEOUT 360
                                                         RUN_SERIAL TRUE)
  add_test(NAME runner.cli.strict_arguments
           COMMAND sh ${CMAKE_CURRENT_SOURCE_DIR}/tests/cli_strict_test.sh $<TARGET_FILE:ooe>
                   ${PROJECT_SOURCE_DIR})
endif()
