# ooe::analysis: results reading, found times from checkpoints, statistics, figures (Cairo),
# HTML report, regression against a baseline.

# Checkpoint maps are read with mapping's SemanticMap::load. Until mapping/ defines it, build the
# stand-in that says so (found times then come from trial.json found_checkpoints). Re-checked
# whenever a mapping source changes.
file(GLOB _ooe_mapping_sources CONFIGURE_DEPENDS ${PROJECT_SOURCE_DIR}/mapping/*.cc)
set(_ooe_have_map_load OFF)
foreach(_f ${_ooe_mapping_sources})
  set_property(DIRECTORY APPEND PROPERTY CMAKE_CONFIGURE_DEPENDS ${_f})
  file(READ ${_f} _content)
  if(_content MATCHES "SemanticMap::load\\(")
    set(_ooe_have_map_load ON)
  endif()
endforeach()
if(_ooe_have_map_load)
  set(_ooe_checkpoint_source checkpoint_maps.cc)
else()
  message(STATUS "analysis: mapping has no SemanticMap::load yet; checkpoint maps not readable")
  set(_ooe_checkpoint_source checkpoint_maps_unavailable.cc)
endif()

add_library(ooe_analysis
  analyze.cc
  found_times.cc
  io.cc
  object_search.cc
  results.cc
  figures.cc
  regress.cc
  report.cc
  stats.cc
  ${_ooe_checkpoint_source})
add_library(ooe::analysis ALIAS ooe_analysis)
target_link_libraries(ooe_analysis PUBLIC ooe::mapping ooe::common nlohmann_json::nlohmann_json
                      PRIVATE PkgConfig::CAIRO)

ooe_add_tests(analysis ooe::analysis
  tests/checkpoint_test.cc
  tests/coverage_test.cc
  tests/figures_test.cc
  tests/found_times_test.cc
  ${PROJECT_SOURCE_DIR}/mapping/tests/test_scenes.cc
  tests/object_search_test.cc
  tests/regress_test.cc
  tests/results_test.cc
  tests/report_test.cc
  tests/stats_test.cc
  tests/variants_test.cc)
