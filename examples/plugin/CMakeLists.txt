# A plugin for the installed `ooe` (a planner, a detector and a world source; plugin.cc):
#   cmake -S examples/plugin -B /tmp/plugin -DCMAKE_PREFIX_PATH=<prefix>
#   cmake --build /tmp/plugin
#   <prefix>/bin/ooe sweep SWEEP.yaml --plugin /tmp/plugin/libooe_example_plugin.so --out OUT
cmake_minimum_required(VERSION 3.25)
project(ooe_example_plugin LANGUAGES CXX)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
if(NOT CMAKE_BUILD_TYPE)
  set(CMAKE_BUILD_TYPE Release)
endif()

find_package(ooe 0.1 REQUIRED)

# MODULE: a library to dlopen. ooe::plugin gives the headers only: the symbols come from the
# `ooe` executable that loads it.
add_library(ooe_example_plugin MODULE plugin.cc)
target_link_libraries(ooe_example_plugin PRIVATE ooe::plugin)
