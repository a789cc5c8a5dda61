add_library(ooe_worlds
  building.cc
  maze.cc
  objects.cc
  placement.cc
  walled_floor.cc
  warehouse.cc
  world_files.cc
  yard.cc)
add_library(ooe::worlds ALIAS ooe_worlds)
target_link_libraries(ooe_worlds PUBLIC ooe::sim ooe::common)
target_link_libraries(ooe_worlds PRIVATE tinyxml2::tinyxml2)

ooe_add_tests(worlds ooe::worlds
  tests/maze_test.cc
  tests/mesh_test.cc
  tests/placement_test.cc)
