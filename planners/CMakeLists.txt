# The SemanticMap adapter needs mapping's implementation to link; until mapping/semantic_map.cc
# exists, a stand-in makes planners require PlannerInput::view (unit tests do not need the map).
if(EXISTS ${PROJECT_SOURCE_DIR}/mapping/semantic_map.cc)
  set(OOE_PLANNERS_MAP_ADAPTER semantic_map_view.cc)
else()
  set(OOE_PLANNERS_MAP_ADAPTER semantic_map_view_unavailable.cc)
endif()

add_library(ooe_planners
  aeos_planner.cc
  config.cc
  grid_map.cc
  map_view.cc
  node_grid.cc
  planner.cc
  rrt_star_planner.cc
  traversability.cc
  visibility.cc
  ${OOE_PLANNERS_MAP_ADAPTER})
add_library(ooe::planners ALIAS ooe_planners)
target_link_libraries(ooe_planners PUBLIC ooe::mapping ooe::common)

ooe_add_tests(planners ooe::planners
  tests/map_view_test.cc
  tests/visibility_test.cc
  tests/traversability_test.cc
  tests/planner_test.cc)
