#pragma once
// Two ways to run task(i) for i = 0..count-1 on std::threads. Tasks pick indices from an atomic
// counter, so which thread runs which index varies, but each task's result must depend on its
// index only. The first exception is rethrown.
// - parallel_for: a fork-join on fresh threads (the outer search's starts: long tasks).
// - ThreadPool: persistent workers (the k inner solves of one evaluation: short tasks, where
//   starting threads would cost more than the solves).

#include <algorithm>
#include <atomic>
#include <condition_variable>
#include <deque>
#include <exception>
#include <functional>
#include <memory>
#include <mutex>
#include <thread>
#include <vector>

namespace ttsep::outer {

// threads <= 0: std::thread::hardware_concurrency(). Returns the number of workers used.
inline int parallel_for(int count, int threads, const std::function<void(int)>& task) {
  if (count <= 0) return 0;
  if (threads <= 0) threads = static_cast<int>(std::max(1u, std::thread::hardware_concurrency()));
  threads = std::min(threads, count);
  std::atomic<int> next{0};
  std::exception_ptr error;
  std::mutex error_mutex;
  auto worker = [&]() {
    for (int i = next.fetch_add(1); i < count; i = next.fetch_add(1)) {
      try {
        task(i);
      } catch (...) {
        std::lock_guard<std::mutex> lock(error_mutex);
        if (!error) error = std::current_exception();
      }
    }
  };
  if (threads == 1) {
    worker();
  } else {
    std::vector<std::thread> pool;
    pool.reserve(static_cast<std::size_t>(threads));
    for (int t = 0; t < threads; ++t) pool.emplace_back(worker);
    for (std::thread& t : pool) t.join();
  }
  if (error) std::rethrow_exception(error);
  return threads;
}

// A persistent pool. run() may be called from several threads at once (the outer search's
// starts each evaluate on the same problem): each call is a job in a queue, the calling thread
// works on its own job too, so a job finishes even when every worker is busy elsewhere.
class ThreadPool {
 public:
  // threads <= 0: hardware concurrency. The calling thread counts as one: threads - 1 workers.
  explicit ThreadPool(int threads = 0) {
    if (threads <= 0) threads = static_cast<int>(std::max(1u, std::thread::hardware_concurrency()));
    for (int t = 1; t < threads; ++t) workers_.emplace_back([this] { work(); });
  }
  ~ThreadPool() {
    {
      std::lock_guard<std::mutex> lock(mutex_);
      stopping_ = true;
    }
    wake_.notify_all();
    for (std::thread& t : workers_) t.join();
  }
  ThreadPool(const ThreadPool&) = delete;
  ThreadPool& operator=(const ThreadPool&) = delete;

  int threads() const { return static_cast<int>(workers_.size()) + 1; }

  void run(int count, const std::function<void(int)>& task) {
    if (count <= 0) return;
    if (count == 1 || workers_.empty()) {
      for (int i = 0; i < count; ++i) task(i);
      return;
    }
    auto job = std::make_shared<Job>();
    job->task = &task;
    job->count = count;
    {
      std::lock_guard<std::mutex> lock(mutex_);
      queue_.push_back(job);
    }
    wake_.notify_all();
    job->drain();
    {
      std::unique_lock<std::mutex> lock(job->mutex);
      job->finished.wait(lock, [&] { return job->done == job->count; });
    }
    {
      std::lock_guard<std::mutex> lock(mutex_);
      queue_.erase(std::remove(queue_.begin(), queue_.end(), job), queue_.end());
    }
    if (job->error) std::rethrow_exception(job->error);
  }

 private:
  struct Job {
    const std::function<void(int)>* task = nullptr;
    int count = 0;
    std::atomic<int> next{0};
    std::mutex mutex;
    std::condition_variable finished;
    int done = 0;  // guarded by mutex
    std::exception_ptr error;

    bool exhausted() const { return next.load() >= count; }
    void drain() {
      for (int i = next.fetch_add(1); i < count; i = next.fetch_add(1)) {
        std::exception_ptr e;
        try {
          (*task)(i);
        } catch (...) {
          e = std::current_exception();
        }
        std::lock_guard<std::mutex> lock(mutex);
        if (e && !error) error = e;
        if (++done == count) finished.notify_all();
      }
    }
  };

  void work() {
    for (;;) {
      std::shared_ptr<Job> job;
      {
        std::unique_lock<std::mutex> lock(mutex_);
        wake_.wait(lock, [&] {
          if (stopping_) return true;
          for (const auto& j : queue_) {
            if (!j->exhausted()) return true;
          }
          return false;
        });
        if (stopping_) return;
        for (const auto& j : queue_) {
          if (!j->exhausted()) {
            job = j;
            break;
          }
        }
      }
      if (job) job->drain();
    }
  }

  std::mutex mutex_;
  std::condition_variable wake_;
  std::deque<std::shared_ptr<Job>> queue_;
  std::vector<std::thread> workers_;
  bool stopping_ = false;
};

}  // namespace ttsep::outer
