#pragma once
// The fuzz harnesses' bodies, one per reader of user and results files. Each takes any bytes and
// returns 0; it aborts (a finding) only when a reader breaks its contract: an exception other than
// InputError, readers that disagree, a resolved file that does not round-trip. libFuzzer drives
// them from fuzz/*_fuzzer.cc (clang, scripts/fuzz); fuzz/corpus_test.cc replays the seed corpus
// and every past finding through them in the normal build.
#include <cstddef>
#include <cstdint>

namespace ooe::fuzz {

int fuzzScenario(const uint8_t* data, size_t size);    // parseScenario, toYaml round trip.
int fuzzSweep(const uint8_t* data, size_t size);       // loadSweep, expandTrials.
int fuzzTrialJson(const uint8_t* data, size_t size);   // analysis::readTrial.
int fuzzCheckpoint(const uint8_t* data, size_t size);  // SemanticMap::load and labels-only read.
// The same on a well-formed file around the input as its uncompressed payload (header, sizes and
// CRC right), so that mutations reach the block and label parsers past zlib and the CRC.
int fuzzCheckpointPayload(const uint8_t* data, size_t size);

}  // namespace ooe::fuzz
