#pragma once
// A fixed set of worker threads for data-parallel loops. run(n, fn) splits [0, n) into one
// contiguous chunk per thread (the calling thread takes chunk 0) and returns when all are done.
// Work items must be independent; reductions are the caller's, in a fixed order, after run().
#include <condition_variable>
#include <cstddef>
#include <exception>
#include <functional>
#include <mutex>
#include <thread>
#include <vector>

namespace steadymap::internal {

class WorkerPool {
 public:
  /// num_threads ≥ 1 threads in total, including the caller of run().
  explicit WorkerPool(std::size_t num_threads);
  ~WorkerPool();
  WorkerPool(const WorkerPool&) = delete;
  WorkerPool& operator=(const WorkerPool&) = delete;

  std::size_t num_threads() const { return workers_.size() + 1; }
  /// Calls fn(begin, end) on disjoint chunks covering [0, n). Rethrows the first exception.
  void run(std::size_t n, const std::function<void(std::size_t begin, std::size_t end)>& fn);

 private:
  void worker_loop(std::size_t chunk);
  void run_chunk(std::size_t chunk);

  std::vector<std::thread> workers_;
  std::mutex mutex_;
  std::condition_variable start_cv_, done_cv_;
  const std::function<void(std::size_t, std::size_t)>* job_ = nullptr;
  std::size_t job_size_ = 0;
  std::size_t generation_ = 0;
  std::size_t pending_ = 0;
  bool stop_ = false;
  std::exception_ptr error_;
};

}  // namespace steadymap::internal
