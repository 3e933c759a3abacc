#include "sandbox/world_builder.hpp"

#include <cmath>
#include <cstdio>
#include <stdexcept>
#include <utility>

namespace lahaut::sandbox {
namespace {

// 20000 -> "20,000" (counts are never negative: the scene's checks)
std::string grouped(int n) {
  const std::string digits = std::to_string(n);
  std::string out;
  for (size_t i = 0; i < digits.size(); ++i) {
    if (i > 0 && (digits.size() - i) % 3 == 0) out += ',';
    out += digits[i];
  }
  return out;
}

}  // namespace

WorldBuilder::~WorldBuilder() {
  if (thread_.joinable()) thread_.join();
}

void WorldBuilder::start(SceneSpec spec, std::string backend) {
  if (thread_.joinable()) throw std::logic_error("WorldBuilder: a build is already under way");
  what_ = spec.name + ": " + grouped(spec.balloons.count) + (spec.balloons.count == 1 ? " balloon" : " balloons") +
          " on " + backend;
  done_.store(false, std::memory_order_relaxed);
  built_.reset();
  error_ = nullptr;
  start_ = std::chrono::steady_clock::now();
  thread_ = std::thread([this, spec = std::move(spec), backend = std::move(backend)] {
    try {
      built_ = std::make_unique<Simulation>(spec, backend);
    } catch (...) {
      error_ = std::current_exception();  // a bad_alloc under --max-memory, a scene the backend refuses
    }
    done_.store(true, std::memory_order_release);
  });
}

void WorldBuilder::start_swap(Simulation& sim, std::string backend) {
  if (thread_.joinable()) throw std::logic_error("WorldBuilder: a build is already under way");
  what_ = sim.spec().name + ": " + grouped(static_cast<int>(sim.snapshot().balloons.size())) +
          " balloons carried over to " + backend;
  done_.store(false, std::memory_order_relaxed);
  built_.reset();
  error_ = nullptr;
  start_ = std::chrono::steady_clock::now();
  thread_ = std::thread([this, &sim, backend = std::move(backend)] {
    try {
      sim.switch_backend(backend);
    } catch (...) {
      error_ = std::current_exception();
    }
    done_.store(true, std::memory_order_release);
  });
}

void WorldBuilder::take_swap() {
  if (!thread_.joinable()) throw std::logic_error("WorldBuilder: nothing was swapped");
  thread_.join();
  if (error_) std::rethrow_exception(std::exchange(error_, nullptr));
}

double WorldBuilder::seconds() const {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - start_).count();
}

std::string WorldBuilder::progress_line() const {
  char s[32];
  std::snprintf(s, sizeof s, ", %.0f s", std::floor(seconds()));
  return "building " + what_ + s;
}

std::unique_ptr<Simulation> WorldBuilder::take() {
  if (!thread_.joinable()) throw std::logic_error("WorldBuilder: nothing was built");
  thread_.join();
  if (error_) std::rethrow_exception(std::exchange(error_, nullptr));
  return std::move(built_);
}

}  // namespace lahaut::sandbox
