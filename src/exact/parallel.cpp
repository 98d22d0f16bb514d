// A small thread pool for independent index ranges (exact/parallel.hpp).
#include "certmesh/exact/parallel.hpp"

#include <algorithm>
#include <atomic>
#include <condition_variable>
#include <cstdint>
#include <exception>
#include <limits>
#include <mutex>
#include <stdexcept>
#include <thread>
#include <vector>

namespace certmesh {

unsigned default_thread_count() { return std::max(1u, std::thread::hardware_concurrency()); }

namespace {

// The shared state of one parallel_for call.
class Run {
 public:
  Run(std::size_t n, std::size_t chunk, const std::function<void(std::size_t)>& f) : n_(n), chunk_(chunk), f_(f) {}

  // Takes chunks until the range is done or an index at or above a failed one comes up.
  void work() {
    for (;;) {
      const std::size_t begin = next_.fetch_add(chunk_);
      if (begin >= n_) return;
      const std::size_t end = std::min(n_, begin + chunk_);
      for (std::size_t i = begin; i < end; ++i) {
        if (i >= failed_.load()) return;
        try {
          f_(i);
        } catch (...) {
          fail(i, std::current_exception());
          return;
        }
      }
    }
  }

  void rethrow_first() const {
    if (error_) std::rethrow_exception(error_);
  }

 private:
  std::size_t n_, chunk_;
  const std::function<void(std::size_t)>& f_;
  std::atomic<std::size_t> next_{0};
  std::atomic<std::size_t> failed_{std::numeric_limits<std::size_t>::max()};
  std::mutex mutex_;
  std::exception_ptr error_;

  void fail(std::size_t i, std::exception_ptr e) {
    const std::lock_guard<std::mutex> lock(mutex_);
    if (i < failed_.load()) {
      failed_.store(i);
      error_ = std::move(e);
    }
  }
};

// Helper threads kept for the whole process: starting threads per call would make the
// caller wait for helpers the scheduler has not run yet (on a loaded machine milliseconds per
// call, and step 2 calls once per round). A helper joins a run only while it is current; the
// caller does whatever nobody took and waits only for helpers that did join.
class Pool {
 public:
  ~Pool() {
    {
      const std::lock_guard<std::mutex> lock(mutex_);
      stop_ = true;
    }
    wake_.notify_all();
    for (std::thread& t : threads_) t.join();
  }

  // Runs `run` on this thread and up to `helpers` pool threads; false (nothing done) when
  // another call is using the pool (concurrent or nested calls run inline instead).
  bool run(Run& run, std::size_t helpers) {
    // a flag, not a mutex: a nested call comes from a thread that may hold it already
    bool expected = false;
    if (!busy_.compare_exchange_strong(expected, true)) return false;
    struct Release {
      std::atomic<bool>& flag;
      ~Release() { flag.store(false); }
    } release{busy_};
    {
      const std::lock_guard<std::mutex> lock(mutex_);
      try {
        while (threads_.size() < helpers) threads_.emplace_back([this] { helper(); });
      } catch (...) {
        // no more threads (resources): the ones there and the caller do the work
      }
      job_ = &run;
      ++generation_;
      joined_ = 0;
      wanted_ = helpers;
    }
    wake_.notify_all();
    run.work();
    std::unique_lock<std::mutex> lock(mutex_);
    job_ = nullptr;  // helpers waking from now on skip this run
    idle_.wait(lock, [this] { return active_ == 0; });
    return true;
  }

 private:
  std::atomic<bool> busy_{false};  // one run at a time
  std::mutex mutex_;  // everything below
  std::condition_variable wake_, idle_;
  std::vector<std::thread> threads_;
  Run* job_ = nullptr;
  std::uint64_t generation_ = 0;
  std::size_t joined_ = 0, wanted_ = 0, active_ = 0;
  bool stop_ = false;

  void helper() {
    std::uint64_t seen = 0;
    std::unique_lock<std::mutex> lock(mutex_);
    for (;;) {
      wake_.wait(lock, [&] { return stop_ || (job_ != nullptr && generation_ != seen); });
      if (stop_) return;
      seen = generation_;
      if (joined_ >= wanted_) continue;
      ++joined_;
      ++active_;
      Run* job = job_;
      lock.unlock();
      job->work();
      lock.lock();
      if (--active_ == 0) idle_.notify_all();
    }
  }
};

Pool& pool() {
  static Pool p;
  return p;
}

}  // namespace

void parallel_for(unsigned threads, std::size_t n, const std::function<void(std::size_t)>& f) {
  if (threads == 0) throw std::invalid_argument("parallel_for: the thread count must be at least 1");
  // Chunks of a few items keep the counter cheap; 4 chunks per thread and more balance
  // items of very different cost (an envelope next to a sharp corner against a free one).
  const std::size_t chunk = std::clamp<std::size_t>(n / (16 * std::size_t{threads}), 1, 64);
  const std::size_t helpers = std::min<std::size_t>(threads - 1, n <= chunk ? 0 : (n - 1) / chunk);
  if (helpers > 0) {
    Run run(n, chunk, f);
    if (pool().run(run, helpers)) {
      run.rethrow_first();
      return;
    }
  }
  for (std::size_t i = 0; i < n; ++i) f(i);
}

}  // namespace certmesh
