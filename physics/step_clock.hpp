// StepClock: the wall time and the CPU time of the calling thread across a backend's step.
// The CPU time does not count the time the step waited for a core on a loaded machine (with a
// second worker thread it leaves out the worker's share).
#pragma once

#include <chrono>
#include <ctime>

namespace lahaut {

class StepClock {
 public:
  StepClock() : wall_(std::chrono::steady_clock::now()), cpu_(cpu_ms()) {}
  double wall_ms() const {
    return std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - wall_).count();
  }
  double thread_cpu_ms() const { return cpu_ms() - cpu_; }

  static double cpu_ms() {
    timespec t{};
    clock_gettime(CLOCK_THREAD_CPUTIME_ID, &t);
    return t.tv_sec * 1e3 + t.tv_nsec * 1e-6;
  }

 private:
  std::chrono::steady_clock::time_point wall_;
  double cpu_;
};

}  // namespace lahaut
