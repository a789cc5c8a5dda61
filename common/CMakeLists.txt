add_library(ooe_common
  camera.cc
  detection_types.cc
  files.cc
  geometry.cc
  numbers.cc
  params.cc
  rng.cc
  status.cc)
add_library(ooe::common ALIAS ooe_common)
target_include_directories(ooe_common PUBLIC $<BUILD_INTERFACE:${PROJECT_BINARY_DIR}/include>
                                             $<INSTALL_INTERFACE:include>)
target_link_libraries(ooe_common PUBLIC Eigen3::Eigen)

ooe_add_tests(common ooe::common
  tests/camera_test.cc
  tests/geometry_test.cc
  tests/numbers_test.cc
  tests/params_test.cc
  tests/rng_test.cc)
