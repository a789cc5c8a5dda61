add_library(ooe_sim
  collision.cc
  config.cc
  depth_noise.cc
  flight_space.cc
  free_space.cc
  mesh.cc
  renderer.cc
  trajectory.cc)
add_library(ooe::sim ALIAS ooe_sim)
# OpenGL (OSMesa), Bullet and Ceres stay private: sim's public headers use Eigen and common/ only.
target_include_directories(ooe_sim SYSTEM PRIVATE ${BULLET_INCLUDE_DIRS})
target_link_libraries(ooe_sim
  PUBLIC ooe::common
  PRIVATE assimp::assimp PkgConfig::OSMESA ${BULLET_COLLISION_LIBRARY} ${BULLET_MATH_LIBRARY}
          Ceres::ceres)

ooe_add_tests(sim ooe::sim
  tests/collision_test.cc
  tests/depth_noise_test.cc
  tests/flight_space_test.cc
  tests/free_space_test.cc
  tests/mesh_test.cc
  tests/renderer_test.cc
  tests/trajectory_test.cc)
