# install.cmake_export's second consumer (examples/tests/cmake_export_test.sh), built against the
# installed package:
#   mapping_only    includes <ooe/mapping/semantic_map.h> and links ooe::mapping alone (the test
#                   checks it links nothing of sim/, detection/ or analysis/);
#   whole_package   includes every installed header in one translation unit and links ooe::runner,
#                   pulling in the objects that use each third-party library, so the exported link
#                   interfaces (Bullet, OSMesa, Ceres, assimp, OpenCV, yaml-cpp, Cairo, ...) are
#                   complete.
cmake_minimum_required(VERSION 3.25)
project(ooe_consumer LANGUAGES CXX)
set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
find_package(ooe 0.1 REQUIRED)

add_executable(mapping_only mapping_only.cc)
target_link_libraries(mapping_only PRIVATE ooe::mapping)

get_target_property(_ooe_include ooe::common INTERFACE_INCLUDE_DIRECTORIES)
file(GLOB _ooe_headers RELATIVE ${_ooe_include} ${_ooe_include}/ooe/*/*.h)
list(LENGTH _ooe_headers _n)
if(_n LESS 50)
  message(FATAL_ERROR "only ${_n} headers under ${_ooe_include}/ooe")
endif()
set(_content "")
foreach(_h ${_ooe_headers})
  string(APPEND _content "#include <${_h}>\n")
endforeach()
file(WRITE ${PROJECT_BINARY_DIR}/ooe_all_headers.h "${_content}")
add_executable(whole_package whole_package.cc)
target_include_directories(whole_package PRIVATE ${PROJECT_BINARY_DIR})
target_link_libraries(whole_package PRIVATE ooe::runner)
