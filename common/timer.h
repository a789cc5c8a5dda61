#pragma once
// A scope's wall time added to a counter on destruction (reporting only, never a decision).

#include <chrono>
#include <ratio>

namespace ooe {

// Period is the counter's unit: std::milli (default) for milliseconds, std::ratio<1> for seconds.
template <class Period = std::milli>
class ScopedTimer {
 public:
  explicit ScopedTimer(double* acc) : acc_(acc), t0_(std::chrono::steady_clock::now()) {}
  ~ScopedTimer() {
    *acc_ += std::chrono::duration<double, Period>(std::chrono::steady_clock::now() - t0_).count();
  }
  ScopedTimer(const ScopedTimer&) = delete;
  ScopedTimer& operator=(const ScopedTimer&) = delete;

 private:
  double* acc_;
  std::chrono::steady_clock::time_point t0_;
};

}  // namespace ooe
