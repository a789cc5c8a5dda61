add_library(ooe_mapping
  checkpoint.cc
  config.cc
  esdf.cc
  object_hypotheses.cc
  ply.cc
  projective.cc
  semantic_map.cc
  wavefront.cc)
add_library(ooe::mapping ALIAS ooe_mapping)
target_link_libraries(ooe_mapping PUBLIC ooe::common PRIVATE ZLIB::ZLIB)
# The projective integrator's voxel loop at -O3: 4 % less integration time on bench_trial, the
# same maps (no fast-math: IEEE results as at -O2). The sanitizer build keeps its own level.
if(NOT OOE_SANITIZE)
  set_source_files_properties(projective.cc PROPERTIES COMPILE_OPTIONS "-O3")
endif()

ooe_add_tests(mapping ooe::mapping
  tests/test_scenes.cc
  tests/tsdf_test.cc
  tests/esdf_test.cc
  tests/wavefront_test.cc
  tests/object_hypotheses_test.cc
  tests/checkpoint_test.cc
  tests/checkpoint_corrupt_test.cc)
# The PLY test reads the export with assimp, as a user's tools would (test only: mapping/ itself
# never links assimp).
if(TARGET ooe_mapping_tests)
  target_link_libraries(ooe_mapping_tests PRIVATE assimp::assimp ZLIB::ZLIB)
endif()
