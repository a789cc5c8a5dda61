// libFuzzer entry point for fuzzCheckpoint (fuzz/harnesses.h).
#include "ooe/fuzz/harnesses.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  return ooe::fuzz::fuzzCheckpoint(data, size);
}
