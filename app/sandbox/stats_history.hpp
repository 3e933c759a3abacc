// StatsHistory: the last few seconds of each statistic the Stats panel plots, as fixed-size
// ring buffers read oldest first by ImGui::PlotLines (values + offset). Header-only and GL-free.
#pragma once

#include <algorithm>
#include <array>
#include <cstddef>
#include <vector>

namespace lahaut::sandbox {

class Series {
 public:
  explicit Series(std::size_t capacity = 600) : values_(std::max<std::size_t>(1, capacity), 0.0f) {}
  void push(float v) {
    values_[next_] = v;
    next_ = (next_ + 1) % values_.size();
    size_ = std::min(size_ + 1, values_.size());
  }
  void clear() {
    std::fill(values_.begin(), values_.end(), 0.0f);
    next_ = size_ = 0;
  }
  std::size_t size() const { return size_; }
  std::size_t capacity() const { return values_.size(); }
  // For PlotLines(values, count, offset): the buffer, its length and where the oldest sits.
  const float* data() const { return values_.data(); }
  int plot_count() const {
    return static_cast<int>(size_ < values_.size() ? size_ : values_.size());
  }
  int plot_offset() const { return size_ < values_.size() ? 0 : static_cast<int>(next_); }
  float latest() const {
    return size_ == 0 ? 0.0f : values_[(next_ + values_.size() - 1) % values_.size()];
  }
  float min() const {
    return size_ == 0 ? 0.0f : *std::min_element(values_.begin(), values_.begin() + extent());
  }
  float max() const {
    return size_ == 0 ? 0.0f : *std::max_element(values_.begin(), values_.begin() + extent());
  }

 private:
  std::ptrdiff_t extent() const {
    return static_cast<std::ptrdiff_t>(size_ < values_.size() ? size_ : values_.size());
  }
  std::vector<float> values_;
  std::size_t next_ = 0, size_ = 0;
};

// One sample per tick of `period` seconds of wall time (so ~10 s of history at any frame rate).
struct StatsHistory {
  static constexpr double kPeriod = 1.0 / 30.0;
  static constexpr std::size_t kSamples = 300;  // 10 s at kPeriod

  enum Stat { kFps, kStepMs, kAttached, kFree, kAltitude, kSpeed, kStretch, kPenetration, kCount };
  std::array<Series, kCount> series{Series(kSamples), Series(kSamples), Series(kSamples),
                                    Series(kSamples), Series(kSamples), Series(kSamples),
                                    Series(kSamples), Series(kSamples)};
  double since_sample = 0.0;

  // Returns true when this call took a sample.
  bool tick(double wall_dt, const std::array<float, kCount>& now) {
    since_sample += wall_dt;
    // (A hair of slack: two 1/60 s frames make one 1/30 s period despite rounding.)
    if (since_sample + 1e-9 < kPeriod && series[0].size() > 0) return false;
    since_sample = std::min(since_sample - kPeriod, kPeriod);
    if (since_sample < 0.0) since_sample = 0.0;
    for (int i = 0; i < kCount; ++i) series[i].push(now[i]);
    return true;
  }
  void clear() {
    for (Series& s : series) s.clear();
    since_sample = 0.0;
  }
};

}  // namespace lahaut::sandbox
