add_library(ooe_common
  camera.cc
  detection_types.cc
  geometry.cc
  rng.cc
  status.cc)
add_library(ooe::common ALIAS ooe_common)
target_include_directories(ooe_common PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(ooe_common PUBLIC Eigen3::Eigen)

ooe_add_tests(common ooe::common
  tests/camera_test.cc
  tests/geometry_test.cc
  tests/rng_test.cc)
