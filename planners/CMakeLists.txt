add_library(ooe_planners
  config.cc)
add_library(ooe::planners ALIAS ooe_planners)
target_link_libraries(ooe_planners PUBLIC ooe::mapping ooe::common)
