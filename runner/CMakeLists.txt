add_library(ooe_runner
  cli/args.cc
  provenance.cc
  io.cc
  plugin.cc
  replay.cc
  sweep.cc
  sensor_source.cc
  sweep_plan.cc
  top_view.cc
  trial.cc
  trial_recorder.cc)
add_library(ooe::runner ALIAS ooe_runner)
target_link_libraries(ooe_runner PUBLIC ooe::scenarios ooe::analysis ooe::sim ooe::detection
                      ooe::mapping ooe::planners ooe::common nlohmann_json::nlohmann_json)
# replay.cc writes videos.
target_link_libraries(ooe_runner PRIVATE opencv_videoio)
# Build tree only: the installed ooe_version.h lies beside the runner headers (OoeInstall.cmake).
target_include_directories(ooe_runner PUBLIC $<BUILD_INTERFACE:${PROJECT_BINARY_DIR}/generated>)
add_dependencies(ooe_runner ooe_version_header)

# The `ooe` command: one file per subcommand under cli/, each registering itself.
file(GLOB OOE_COMMAND_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/cli/cmd_*.cc)
add_executable(ooe cli/main.cc ${OOE_COMMAND_SOURCES})
# With OOE_UNITY_SOURCES (the default) the subcommands compile as one translation unit: each file
# alone spent most of its time parsing the same headers (16 files: 153 CPU s in the Release tree,
# 37 s as one; 256 and 42 s in the sanitizers' tree). Each file keeps its helpers in a namespace
# named after it.
if(OOE_UNITY_SOURCES)
  set_target_properties(ooe PROPERTIES UNITY_BUILD ON UNITY_BUILD_BATCH_SIZE 0)
endif()
# `ooe sweep` hands a sweep with Python planners to this interpreter (python3 -m ooe sweep).
if(NOT Python_EXECUTABLE)
  set(_ooe_python /usr/bin/python3)
else()
  set(_ooe_python ${Python_EXECUTABLE})
endif()
target_compile_definitions(ooe PRIVATE OOE_PYTHON_EXECUTABLE="${_ooe_python}")
# Plugins (plugin.h) find ooe's symbols in this executable: every ooe library is linked whole (a
# plugin may call what ooe itself never does) and the executable exports its symbols.
set(_ooe_whole)
foreach(_m common sim worlds detection mapping planners scenarios runner analysis)
  list(APPEND _ooe_whole ooe_${_m})
endforeach()
target_link_libraries(ooe PRIVATE -Wl,--whole-archive ${_ooe_whole} -Wl,--no-whole-archive
                                  ooe::runner ${CMAKE_DL_LIBS})
set_target_properties(ooe PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR}
                                     ENABLE_EXPORTS ON)

# ooe::plugin: what a plugin compiles against. Headers only: linking ooe's static libraries into
# a plugin would give it registries of its own, so its registrations would never reach `ooe`.
add_library(ooe_plugin INTERFACE)
add_library(ooe::plugin ALIAS ooe_plugin)
set_target_properties(ooe_plugin PROPERTIES EXPORT_NAME plugin)
target_include_directories(ooe_plugin INTERFACE
  $<BUILD_INTERFACE:${PROJECT_BINARY_DIR}/include> $<BUILD_INTERFACE:${PROJECT_BINARY_DIR}/generated>
  $<INSTALL_INTERFACE:include>)
target_link_libraries(ooe_plugin INTERFACE Eigen3::Eigen)
target_compile_features(ooe_plugin INTERFACE cxx_std_20)

ooe_add_tests(runner ooe::runner
  tests/args_test.cc
  tests/sweep_test.cc
  tests/trial_test.cc
  tests/first_detection_test.cc
  tests/brake_test.cc
  tests/object_term_test.cc
  tests/config_extremes_test.cc
  tests/hog_test.cc
  tests/person_mesh_test.cc
  tests/generated_worlds_test.cc
  tests/top_view_test.cc
  tests/prism_bounds_test.cc
  tests/dead_end_test.cc
  tests/replay_test.cc
  tests/results_doc_test.cc
  tests/unseen_geometry_test.cc)

# Plugins loaded into `ooe` (examples/plugin; and libraries that are not plugins, or of another
# version): ooe run/sweep/validate with --plugin and a sweep file's plugins:.
if(OOE_BUILD_TESTS)
  add_library(ooe_test_plugin MODULE ${PROJECT_SOURCE_DIR}/examples/plugin/plugin.cc)
  target_link_libraries(ooe_test_plugin PRIVATE ooe::plugin)
  add_library(ooe_test_not_a_plugin MODULE tests/plugin_fakes.cc)
  add_library(ooe_test_other_version MODULE tests/plugin_fakes.cc)
  target_link_libraries(ooe_test_other_version PRIVATE ooe::plugin)
  target_compile_definitions(ooe_test_other_version PRIVATE OOE_TEST_OTHER_VERSION)
  add_dependencies(ooe_test_plugin ooe_version_header)
  add_dependencies(ooe_test_other_version ooe_version_header)
  add_test(NAME runner.cli.plugins
           COMMAND sh ${CMAKE_CURRENT_SOURCE_DIR}/tests/cli_plugin_test.sh $<TARGET_FILE:ooe>
                   ${PROJECT_SOURCE_DIR} $<TARGET_FILE:ooe_test_plugin>
                   $<TARGET_FILE:ooe_test_not_a_plugin> $<TARGET_FILE:ooe_test_other_version>)
  set_tests_properties(runner.cli.plugins PROPERTIES TIMEOUT 300 LABELS e2e)
endif()

# CI's regression check: a small seeded sweep compared with results/baselines/ci_small_maze.json.
if(OOE_BUILD_TESTS)
  add_test(NAME runner.cli.ci_regression
           COMMAND ${PROJECT_SOURCE_DIR}/scripts/ci_regress $<TARGET_FILE:ooe>
                   ${PROJECT_BINARY_DIR}/ci_regression)
  set_tests_properties(runner.cli.ci_regression PROPERTIES TIMEOUT 900 RUN_SERIAL TRUE LABELS e2e)
  add_test(NAME runner.cli.merge_incomplete
           COMMAND sh ${CMAKE_CURRENT_SOURCE_DIR}/tests/cli_merge_test.sh $<TARGET_FILE:ooe>
                   ${PROJECT_SOURCE_DIR})
  set_tests_properties(runner.cli.merge_incomplete PROPERTIES LABELS e2e)
  add_test(NAME runner.cli.unwritable_output
           COMMAND sh ${CMAKE_CURRENT_SOURCE_DIR}/tests/cli_output_test.sh $<TARGET_FILE:ooe>
                   ${PROJECT_SOURCE_DIR})
  add_test(NAME runner.cli.variants
           COMMAND sh ${CMAKE_CURRENT_SOURCE_DIR}/tests/cli_variants_test.sh $<TARGET_FILE:ooe>
                   ${PROJECT_SOURCE_DIR})
  set_tests_properties(runner.cli.variants PROPERTIES LABELS e2e)
  # A real one-node Slurm on localhost (scripts/slurm_local; needs root and the slurm/munge packages,
  # skipped without): a 2-task job array of --shard auto, merged and compared with the unsharded sweep.
  add_test(NAME runner.cli.slurm_array
           COMMAND sh ${CMAKE_CURRENT_SOURCE_DIR}/tests/cli_slurm_test.sh $<TARGET_FILE:ooe>
                   ${PROJECT_SOURCE_DIR})
  set_tests_properties(runner.cli.slurm_array PROPERTIES SKIP_RETURN_CODE 77 TIMEOUT 360
                                                         RUN_SERIAL TRUE LABELS e2e)
  add_test(NAME runner.cli.strict_arguments
           COMMAND sh ${CMAKE_CURRENT_SOURCE_DIR}/tests/cli_strict_test.sh $<TARGET_FILE:ooe>
                   ${PROJECT_SOURCE_DIR})
  add_test(NAME runner.cli.replay
           COMMAND sh ${CMAKE_CURRENT_SOURCE_DIR}/tests/cli_replay_test.sh $<TARGET_FILE:ooe>
                   ${PROJECT_SOURCE_DIR})
endif()
