// Exercises the harness itself: two variants of a sum, timed in one run, with their ratio.
#include <cstdio>
#include <numeric>
#include <vector>

#include "ooe/bench/harness.h"

int main() {
  std::vector<double> v(1 << 20, 1.0);
  ooe::bench::Suite suite("harness");
  suite.run("sum_all",
            [&] { ooe::bench::doNotOptimize(std::accumulate(v.begin(), v.end(), 0.0)); });
  suite.run("sum_half", [&] {
    ooe::bench::doNotOptimize(std::accumulate(v.begin(), v.begin() + v.size() / 2, 0.0));
  });
  suite.compare("half_vs_all", "sum_half", "sum_all");
  suite.note("peak_rss_mib", std::to_string(ooe::bench::peakRssMiB()));
  suite.print();
  return 0;
}
