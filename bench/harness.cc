#include "ooe/bench/harness.h"

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <fstream>
#include <numeric>
#include <stdexcept>

namespace ooe::bench {

namespace {

double percentile(const std::vector<double>& sorted, double q) {
  if (sorted.empty()) return 0;
  const double pos = q * (sorted.size() - 1);
  const size_t lo = static_cast<size_t>(pos);
  const size_t hi = std::min(lo + 1, sorted.size() - 1);
  return sorted[lo] + (pos - lo) * (sorted[hi] - sorted[lo]);
}

}  // namespace

const Result& Suite::run(const std::string& name, const std::function<void()>& fn,
                         Options options) {
  for (int i = 0; i < options.warmup; ++i) fn();
  std::vector<double> samples;
  samples.reserve(options.repetitions);
  for (int i = 0; i < options.repetitions; ++i) {
    const auto t0 = std::chrono::steady_clock::now();
    fn();
    const auto t1 = std::chrono::steady_clock::now();
    samples.push_back(std::chrono::duration<double, std::milli>(t1 - t0).count());
  }
  return addSamples(name, std::move(samples), options);
}

const Result& Suite::addSamples(const std::string& name, std::vector<double> s, Options options) {
  if (s.empty()) throw std::invalid_argument("bench: no samples for " + name);
  std::sort(s.begin(), s.end());
  Result r;
  r.name = name;
  r.unit = options.unit;
  r.repetitions = static_cast<int>(s.size());
  r.items_per_call = options.items_per_call;
  r.min_ms = s.front();
  r.max_ms = s.back();
  r.median_ms = percentile(s, 0.5);
  r.p95_ms = percentile(s, 0.95);
  r.mean_ms = std::accumulate(s.begin(), s.end(), 0.0) / s.size();
  results_.push_back(r);
  return results_.back();
}

const Result* Suite::find(const std::string& name) const {
  for (const auto& r : results_)
    if (r.name == name) return &r;
  return nullptr;
}

const Ratio& Suite::compare(const std::string& name, const std::string& faster,
                            const std::string& slower) {
  const Result* f = find(faster);
  const Result* s = find(slower);
  if (!f || !s)
    throw std::invalid_argument("bench: compare needs measured " + faster + ", " + slower);
  ratios_.push_back({name, faster, slower, s->perItemMedianMs() / f->perItemMedianMs()});
  return ratios_.back();
}

void Suite::note(const std::string& key, const std::string& value) {
  notes_.emplace_back(key, value);
}

void Suite::print() const {
  std::printf("== bench %s ==\n", name_.c_str());
  std::printf("%-36s %6s %10s %10s %10s %10s %14s\n", "case", "reps", "min ms", "median ms",
              "p95 ms", "max ms", "median ms/item");
  for (const auto& r : results_) {
    std::printf("%-36s %6d %10.4f %10.4f %10.4f %10.4f %10.4f/%s\n", r.name.c_str(), r.repetitions,
                r.min_ms, r.median_ms, r.p95_ms, r.max_ms, r.perItemMedianMs(), r.unit.c_str());
  }
  for (const auto& q : ratios_) {
    std::printf("ratio %-30s %s is %.2fx faster than %s\n", q.name.c_str(), q.numerator.c_str(),
                q.value, q.denominator.c_str());
  }
  for (const auto& [k, v] : notes_) std::printf("note  %-30s %s\n", k.c_str(), v.c_str());
}

void Suite::writeJson(const std::string& path) const {
  std::ofstream out(path);
  out << "{\n  \"suite\": \"" << name_ << "\",\n  \"results\": [\n";
  for (size_t i = 0; i < results_.size(); ++i) {
    const auto& r = results_[i];
    out << "    {\"name\": \"" << r.name << "\", \"unit\": \"" << r.unit
        << "\", \"repetitions\": " << r.repetitions << ", \"items_per_call\": " << r.items_per_call
        << ", \"min_ms\": " << r.min_ms << ", \"median_ms\": " << r.median_ms
        << ", \"p95_ms\": " << r.p95_ms << ", \"max_ms\": " << r.max_ms
        << ", \"mean_ms\": " << r.mean_ms << "}" << (i + 1 < results_.size() ? "," : "") << "\n";
  }
  out << "  ],\n  \"ratios\": [\n";
  for (size_t i = 0; i < ratios_.size(); ++i) {
    const auto& q = ratios_[i];
    out << "    {\"name\": \"" << q.name << "\", \"faster\": \"" << q.numerator
        << "\", \"slower\": \"" << q.denominator << "\", \"ratio\": " << q.value << "}"
        << (i + 1 < ratios_.size() ? "," : "") << "\n";
  }
  out << "  ],\n  \"notes\": {";
  for (size_t i = 0; i < notes_.size(); ++i) {
    out << (i ? ", " : "") << "\"" << notes_[i].first << "\": \"" << notes_[i].second << "\"";
  }
  out << "}\n}\n";
}

}  // namespace ooe::bench
