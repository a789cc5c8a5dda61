add_library(ooe_detection
  config.cc)
add_library(ooe::detection ALIAS ooe_detection)
target_link_libraries(ooe_detection PUBLIC ooe::common)
