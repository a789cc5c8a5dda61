add_library(ooe_detection
  config.cc
  detector.cc
  ground_truth_detector.cc)
add_library(ooe::detection ALIAS ooe_detection)
target_link_libraries(ooe_detection PUBLIC ooe::common)

ooe_add_tests(detection ooe::detection
  tests/ground_truth_detector_test.cc)
