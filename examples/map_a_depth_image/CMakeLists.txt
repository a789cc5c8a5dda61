# Built out of tree against an installed ooe (examples/README.md):
#   cmake -S examples/map_a_depth_image -B /tmp/map_example -DCMAKE_PREFIX_PATH=<prefix>
#   cmake --build /tmp/map_example && /tmp/map_example/map_a_depth_image
cmake_minimum_required(VERSION 3.25)
project(map_a_depth_image LANGUAGES CXX)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
if(NOT CMAKE_BUILD_TYPE)
  set(CMAKE_BUILD_TYPE Release)
endif()

find_package(ooe 0.1 REQUIRED)

add_executable(map_a_depth_image main.cc)
# The map alone: ooe::mapping brings ooe::common (Eigen) and zlib, nothing of the simulator.
target_link_libraries(map_a_depth_image PRIVATE ooe::mapping)
