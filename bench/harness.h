#pragma once
// ooe's own benchmark harness (no Google Benchmark): warm-up, N repetitions, min/median/max,
// results as a table and as JSON, and two variants timed in one run with their ratio.
//
//   ooe::bench::Suite suite("mapping");
//   suite.run("tsdf_fast", [&] { map.integrate(frame); }, {.warmup = 3, .repetitions = 50});
//   suite.compare("ours_vs_octomap", "tsdf_fast", "octomap");  // ratio of medians
//   suite.print();  suite.writeJson("bench_mapping.json");

#include <functional>
#include <string>
#include <vector>

#include "ooe/common/files.h"

namespace ooe::bench {

struct Options {
  int warmup = 2;               // Untimed calls before measuring.
  int repetitions = 20;         // Timed calls.
  double items_per_call = 1.0;  // E.g. frames per call, for per-item figures.
  std::string unit = "call";    // What one item is ("frame", "step").
};

struct Result {
  std::string name;
  std::string unit;
  int repetitions = 0;
  double items_per_call = 1.0;
  double min_ms = 0, median_ms = 0, p95_ms = 0, max_ms = 0, mean_ms = 0;  // Per call.
  double perItemMedianMs() const { return median_ms / items_per_call; }
};

struct Ratio {
  std::string name, numerator, denominator;
  double value = 0;  // median(denominator) / median(numerator): > 1 means numerator is faster.
};

class Suite {
 public:
  explicit Suite(std::string name) : name_(std::move(name)) {}
  const Result& run(const std::string& name, const std::function<void()>& fn, Options options = {});
  // Adds an externally measured result (e.g. from samples taken inside a loop).
  const Result& addSamples(const std::string& name, std::vector<double> samples_ms,
                           Options options = {});
  // Speed-up of `faster` over `slower`: median(slower) / median(faster).
  const Ratio& compare(const std::string& name, const std::string& faster,
                       const std::string& slower);
  void note(const std::string& key, const std::string& value);  // Extra figures (memory, ...).
  void print() const;
  void writeJson(const std::string& path) const;
  const std::vector<Result>& results() const { return results_; }

 private:
  const Result* find(const std::string& name) const;
  std::string name_;
  std::vector<Result> results_;
  std::vector<Ratio> ratios_;
  std::vector<std::pair<std::string, std::string>> notes_;
};

// Peak resident set size of this process so far, in MiB (common/files.h).
using ::ooe::peakRssMiB;

// Keeps the optimiser from deleting a computation whose result is unused.
template <class T>
inline void doNotOptimize(const T& value) {
  asm volatile("" : : "r,m"(value) : "memory");
}

}  // namespace ooe::bench
