add_library(ooe_scenarios
  migrate.cc
  placement.cc
  scenario.cc
  sweep.cc
  world_sources.cc
  yaml_io.cc)
add_library(ooe::scenarios ALIAS ooe_scenarios)
target_link_libraries(ooe_scenarios PUBLIC ooe::worlds ooe::sim ooe::detection ooe::mapping
                      ooe::planners ooe::common yaml-cpp)

ooe_add_tests(scenarios ooe::scenarios
  tests/building_test.cc
  tests/migrate_test.cc
  tests/placement_test.cc
  tests/ranges_test.cc
  tests/scenario_test.cc
  tests/sweep_test.cc
  tests/warehouse_test.cc
  tests/world_files_test.cc
  tests/yard_test.cc)

# Registering components changes every scenario in the process: their own binary.
ooe_add_tests(scenarios_registry ooe::scenarios tests/registry_test.cc)

# The `ooe maze` / `ooe validate` commands end to end (the ooe target is defined in runner/).
if(OOE_BUILD_TESTS)
  add_test(NAME scenarios.cli.maze_and_validate
           COMMAND sh ${CMAKE_CURRENT_SOURCE_DIR}/tests/cli_test.sh $<TARGET_FILE:ooe>
                   ${PROJECT_SOURCE_DIR})
  set_tests_properties(scenarios.cli.maze_and_validate PROPERTIES LABELS e2e)
endif()
if(OOE_BUILD_TESTS)
  add_test(NAME scenarios.cli.gazebo_sweep
           COMMAND sh ${CMAKE_CURRENT_SOURCE_DIR}/tests/cli_gazebo_test.sh $<TARGET_FILE:ooe>
                   ${PROJECT_SOURCE_DIR})
  set_tests_properties(scenarios.cli.gazebo_sweep PROPERTIES TIMEOUT 300 LABELS e2e)
endif()
