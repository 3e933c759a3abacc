// Worker: the custom solver's optional second thread (`lahaut bench --threads 2`). A job is
// split in two halves that touch disjoint data; both() runs the first here and the second on
// the worker, and returns when both are done. With one thread it runs them one after the other,
// so a step does the same arithmetic in the same order either way: the state hash does not
// depend on the thread count. Nothing allocates per call (the halves are passed by reference).
#pragma once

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
      stop_ = false;
      thread_ = std::thread([this] { loop(); });
    } else {
      {
        std::lock_guard<std::mutex> lock(mutex_);
        stop_ = true;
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
    {
      std::lock_guard<std::mutex> lock(mutex_);
      job_ = [](void* f) { (*static_cast<std::remove_reference_t<B>*>(f))(); };
      arg_ = const_cast<void*>(static_cast<const void*>(&b));
      pending_ = true;
    }
    wake_.notify_one();
    a();
    std::unique_lock<std::mutex> lock(mutex_);
    done_.wait(lock, [this] { return !pending_; });
  }

 private:
  void loop() {
    std::unique_lock<std::mutex> lock(mutex_);
    for (;;) {
      wake_.wait(lock, [this] { return pending_ || stop_; });
      if (stop_) return;
      void (*job)(void*) = job_;
      void* arg = arg_;
      lock.unlock();
      job(arg);
      lock.lock();
      pending_ = false;
      done_.notify_one();
    }
  }

  std::thread thread_;
  std::mutex mutex_;
  std::condition_variable wake_, done_;
  void (*job_)(void*) = nullptr;
  void* arg_ = nullptr;
  bool pending_ = false;
  bool stop_ = false;
};

}  // namespace lahaut::custom
