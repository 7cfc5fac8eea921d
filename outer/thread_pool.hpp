#pragma once
// A small fork-join pool on std::thread: runs task(i) for i = 0..count-1 on up to `threads`
// workers. Tasks pick indices from an atomic counter, so which worker runs which index varies,
// but each task's result must depend on its index only. The first exception is rethrown.

#include <algorithm>
#include <atomic>
#include <exception>
#include <functional>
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

}  // namespace ttsep::outer
