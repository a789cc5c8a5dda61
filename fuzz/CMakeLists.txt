# Harnesses for the readers of user and results files (fuzz/harnesses.h). In every build a gtest
# replays the seed corpus and past findings through them; with clang and -DOOE_FUZZ=ON
# (scripts/fuzz) each is also a libFuzzer binary built with AddressSanitizer and UBSan.
add_library(ooe_fuzz_harnesses STATIC harnesses.cc)
target_link_libraries(ooe_fuzz_harnesses PUBLIC ooe::scenarios ooe::analysis ooe::mapping ZLIB::ZLIB)
target_compile_definitions(ooe_fuzz_harnesses PRIVATE OOE_SOURCE_DIR="${PROJECT_SOURCE_DIR}")

ooe_add_tests(fuzz ooe_fuzz_harnesses corpus_test.cc)

if(OOE_FUZZ)
  foreach(name scenario sweep trial_json checkpoint checkpoint_payload)
    add_executable(${name}_fuzzer ${name}_fuzzer.cc)
    target_link_libraries(${name}_fuzzer PRIVATE ooe_fuzz_harnesses)
    target_link_options(${name}_fuzzer PRIVATE -fsanitize=fuzzer)
  endforeach()
endif()
