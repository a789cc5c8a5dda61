# ooe::detection: frames -> boxes (issue 5). Never includes sim/ (runs on a real drone).
add_library(ooe_detection
  color_detector.cc
  config.cc
  detector.cc
  dnn_detector.cc
  ground_truth_detector.cc
  opencv_image.cc)
add_library(ooe::detection ALIAS ooe_detection)
# imgcodecs is not used by the library itself: it is public so that `ooe detect` (which links
# ooe::runner, which links ooe::detection) can encode overlay.png without touching runner/'s build.
target_link_libraries(ooe_detection PUBLIC ooe::common opencv_core opencv_imgproc opencv_dnn
                                           opencv_imgcodecs)
target_include_directories(ooe_detection PUBLIC ${OpenCV_INCLUDE_DIRS})

# Tests may use sim/ (the colour test renders an orange person); the library may not.
set(OOE_DETECTION_TEST_LIBS ooe::detection)
if(TARGET ooe_sim)
  list(APPEND OOE_DETECTION_TEST_LIBS ooe::sim)
endif()
ooe_add_tests(detection "${OOE_DETECTION_TEST_LIBS}"
  tests/color_detector_test.cc
  tests/dnn_detector_test.cc
  tests/ground_truth_detector_test.cc)
if(TARGET ooe_sim AND TARGET ooe_detection_tests)
  target_compile_definitions(ooe_detection_tests PRIVATE OOE_DETECTION_TEST_SIM)
endif()
