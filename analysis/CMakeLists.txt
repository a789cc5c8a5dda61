add_library(ooe_analysis
  placeholder.cc)
add_library(ooe::analysis ALIAS ooe_analysis)
target_link_libraries(ooe_analysis PUBLIC ooe::mapping ooe::common)
