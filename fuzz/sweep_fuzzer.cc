// libFuzzer entry point for fuzzSweep (fuzz/harnesses.h).
#include "ooe/fuzz/harnesses.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  return ooe::fuzz::fuzzSweep(data, size);
}
