add_library(ooe_scenarios
  placeholder.cc)
add_library(ooe::scenarios ALIAS ooe_scenarios)
target_link_libraries(ooe_scenarios PUBLIC ooe::sim ooe::detection ooe::mapping ooe::planners
                      ooe::common yaml-cpp)
