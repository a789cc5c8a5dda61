add_library(ooe_mapping
  config.cc)
add_library(ooe::mapping ALIAS ooe_mapping)
target_link_libraries(ooe_mapping PUBLIC ooe::common)
