add_library(ooe_planners
  aeos_planner.cc
  config.cc
  frontier_planner.cc
  frontier_search.cc
  grid_map.cc
  map_view.cc
  node_grid.cc
  object_tracker.cc
  parts.cc
  planner.cc
  rrt_star_planner.cc
  traversability.cc
  visibility.cc
  semantic_map_view.cc)
add_library(ooe::planners ALIAS ooe_planners)
target_link_libraries(ooe_planners PUBLIC ooe::mapping ooe::common)

ooe_add_tests(planners ooe::planners
  tests/map_view_test.cc
  tests/visibility_test.cc
  tests/traversability_test.cc
  tests/planner_test.cc
  tests/frontier_planner_test.cc
  tests/frontier_search_test.cc
  tests/semantic_map_view_test.cc
  tests/object_tracker_test.cc)
