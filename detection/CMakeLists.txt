# ooe::detection: frames -> boxes (paper §III-B). Never includes sim/ (runs on a real drone).
add_library(ooe_detection
  color_detector.cc
  config.cc
  detector.cc
  dnn_detector.cc
  ground_truth_detector.cc
  hog_detector.cc
  opencv_image.cc)
add_library(ooe::detection ALIAS ooe_detection)
# imgcodecs is not used by the library itself: it is public so that `ooe detect` (which links
# ooe::runner, which links ooe::detection) can encode overlay.png without touching runner/'s build.
target_link_libraries(ooe_detection PUBLIC ooe::common opencv_core opencv_imgproc opencv_dnn
                                           opencv_imgcodecs opencv_objdetect)
target_include_directories(ooe_detection PUBLIC ${OpenCV_INCLUDE_DIRS})

# Tests may use sim/ (the colour test renders an orange person); the library may not.
set(OOE_DETECTION_TEST_LIBS ooe::detection)
if(TARGET ooe_sim)
  list(APPEND OOE_DETECTION_TEST_LIBS ooe::sim)
endif()
ooe_add_tests(detection "${OOE_DETECTION_TEST_LIBS}"
  tests/color_detector_test.cc
  tests/dnn_detector_test.cc
  tests/ground_truth_detector_test.cc
  tests/hog_detector_test.cc)
if(TARGET ooe_sim AND TARGET ooe_detection_tests)
  target_compile_definitions(ooe_detection_tests PRIVATE OOE_DETECTION_TEST_SIM)
endif()

# End-to-end smoke test of `ooe detect` (runner/cli/cmd_detect.cc): render a view of the small maze
# that faces person_2, run the colour detector, check both files and that the person was found.
if(OOE_BUILD_TESTS)
  set(_det_out ${PROJECT_BINARY_DIR}/detection/cli_detect_out)
  add_test(NAME detection.cli_detect
           COMMAND sh -c "rm -rf '${_det_out}' && \
'$<TARGET_FILE:ooe>' detect '${PROJECT_SOURCE_DIR}/scenarios/small_maze.yaml' \
--pose 2.0,5.4,1.2,128 --out '${_det_out}' --detector color && \
test -s '${_det_out}/overlay.png' && \
grep -q '\"detector\": \"color\"' '${_det_out}/detections.json' && \
grep -q '\"class\": \"person\"' '${_det_out}/detections.json' && \
grep -q '\"object\": \"person_2\"' '${_det_out}/detections.json'")
  # A pose without four numbers is bad input: exit code 2 (not 0, not a crash).
  add_test(NAME detection.cli_detect_bad_pose
           COMMAND sh -c "'$<TARGET_FILE:ooe>' detect \
'${PROJECT_SOURCE_DIR}/scenarios/small_maze.yaml' --pose 1,2,3 --out '${_det_out}_bad'; \
test $? -eq 2")
endif()
