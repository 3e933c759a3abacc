// Worker: the custom solver's optional second thread (`lahaut bench --threads 2`). A job is
// split in two halves that touch disjoint data; both() runs the first here and the second on
// the worker, and returns when both are done. With one thread it runs them one after the other,
// so a step does the same arithmetic in the same order either way: the state hash does not
// depend on the thread count. Nothing allocates per call (the halves are passed by reference).
//
// A step hands over a dozen jobs of a fraction of a millisecond each, too short to go through
// the scheduler every time: both sides spin on an atomic for a while before they sleep on a
// condition variable (a worker idle between steps sleeps; one between two jobs of a step does
// not).
#pragma once

#include <atomic>
#include <chrono>
#include <condition_variable>
#include <mutex>
#include <thread>
#include <type_traits>

namespace lahaut::custom {

class Worker {
 public:
  Worker() = default;
  ~Worker() { set_threads(1); }
  Worker(const Worker&) = delete;
  Worker& operator=(const Worker&) = delete;

  // 1: everything on the caller's thread; 2: one extra thread.
  void set_threads(int threads) {
    const bool want = threads >= 2;
    if (want == thread_.joinable()) return;
    if (want) {
      stop_.store(false);
      thread_ = std::thread([this] { loop(); });
    } else {
      {
        std::lock_guard<std::mutex> lock(mutex_);
        stop_.store(true);
      }
      wake_.notify_one();
      thread_.join();
    }
  }
  int threads() const { return thread_.joinable() ? 2 : 1; }

  template <class A, class B>
  void both(A&& a, B&& b) {
    if (!thread_.joinable()) {
      a();
      b();
      return;
    }
    job_ = [](void* f) { (*static_cast<std::remove_reference_t<B>*>(f))(); };
    arg_ = const_cast<void*>(static_cast<const void*>(&b));
    {
      std::lock_guard<std::mutex> lock(mutex_);
      posted_.fetch_add(1, std::memory_order_release);
    }
    wake_.notify_one();
    a();
    // Wait for the worker: spin a while, then sleep.
    const uint64_t want = posted_.load(std::memory_order_relaxed);
    if (!spin([&] { return finished_.load(std::memory_order_acquire) == want; })) {
      std::unique_lock<std::mutex> lock(mutex_);
      done_.wait(lock, [&] { return finished_.load(std::memory_order_acquire) == want; });
    }
  }

 private:
  template <class Ready>
  static bool spin(Ready&& ready) {
    const auto until = std::chrono::steady_clock::now() + std::chrono::microseconds(kSpinMicros);
    for (int i = 0;; ++i) {
      if (ready()) return true;
      if ((i & 63) == 63 && std::chrono::steady_clock::now() > until) return false;
    }
  }

  void loop() {
    uint64_t seen = 0;
    for (;;) {
      auto ready = [&] { return posted_.load(std::memory_order_acquire) != seen || stop_.load(); };
      if (!spin(ready)) {
        std::unique_lock<std::mutex> lock(mutex_);
        wake_.wait(lock, ready);
      }
      if (stop_.load()) return;
      seen = posted_.load(std::memory_order_acquire);
      job_(arg_);
      {
        std::lock_guard<std::mutex> lock(mutex_);
        finished_.store(seen, std::memory_order_release);
      }
      done_.notify_one();
    }
  }

  // How long either side spins before it sleeps.
  static constexpr int kSpinMicros = 50;

  std::thread thread_;
  std::mutex mutex_;
  std::condition_variable wake_, done_;
  void (*job_)(void*) = nullptr;
  void* arg_ = nullptr;
  std::atomic<uint64_t> posted_{0}, finished_{0};
  std::atomic<bool> stop_{false};
};

}  // namespace lahaut::custom
