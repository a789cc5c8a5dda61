# A planner of your own, swept by ooe's sweep machinery and analysed by the installed `ooe`, with
# no edit of ooe (examples/README.md):
#   cmake -S examples/custom_planner_sweep -B /tmp/custom -DCMAKE_PREFIX_PATH=<prefix>
#   cmake --build /tmp/custom && /tmp/custom/custom_planner_sweep SWEEP.yaml OUT_DIR
cmake_minimum_required(VERSION 3.25)
project(custom_planner_sweep LANGUAGES CXX)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
if(NOT CMAKE_BUILD_TYPE)
  set(CMAKE_BUILD_TYPE Release)
endif()

find_package(ooe 0.1 REQUIRED)

add_executable(custom_planner_sweep main.cc)
# The runner brings the simulator, the detectors, the map and the planners' registry.
target_link_libraries(custom_planner_sweep PRIVATE ooe::runner)
