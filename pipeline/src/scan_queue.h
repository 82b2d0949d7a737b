#pragma once
// Internal: a bounded queue between the thread that prepares scans and the thread that consumes
// them, so both cores work: `build` (read, labels, partition, deskew → the map) and `localize`
// (read, deskew, labels, partition → the filter). Order is preserved, and the producer does its
// work in scan order exactly as one thread would, so the output does not depend on the overlap. A
// producer error stops the queue and is rethrown by JoinOnExit::finish.
#include <condition_variable>
#include <cstdint>
#include <deque>
#include <exception>
#include <functional>
#include <mutex>
#include <thread>

namespace steadymap {

template <class Item>
class ScanQueue {
 public:
  explicit ScanQueue(std::size_t capacity) : capacity_(capacity) {}

  /// Producer side: makes items [first, end) in order and queues them.
  void produce(const std::function<void(std::uint64_t, Item*)>& make, std::uint64_t first, std::uint64_t end) {
    try {
      for (std::uint64_t g = first; g < end; ++g) {
        Item item;
        make(g, &item);
        std::unique_lock<std::mutex> lock(mutex_);
        changed_.wait(lock, [&] { return queue_.size() < capacity_ || cancelled_; });
        if (cancelled_) return;
        queue_.push_back(std::move(item));
        changed_.notify_all();
      }
    } catch (...) {
      std::lock_guard<std::mutex> lock(mutex_);
      error_ = std::current_exception();
    }
    std::lock_guard<std::mutex> lock(mutex_);
    done_ = true;
    changed_.notify_all();
  }
  /// Consumer side: the next item, or false when the producer finished (or failed).
  bool pop(Item* out) {
    std::unique_lock<std::mutex> lock(mutex_);
    changed_.wait(lock, [&] { return !queue_.empty() || done_; });
    if (queue_.empty() || error_) return false;
    *out = std::move(queue_.front());
    queue_.pop_front();
    changed_.notify_all();
    return true;
  }
  void cancel() {
    std::lock_guard<std::mutex> lock(mutex_);
    cancelled_ = true;
    changed_.notify_all();
  }
  std::exception_ptr error() {
    std::lock_guard<std::mutex> lock(mutex_);
    return error_;
  }

 private:
  std::size_t capacity_;
  std::mutex mutex_;
  std::condition_variable changed_;
  std::deque<Item> queue_;
  bool done_ = false, cancelled_ = false;
  std::exception_ptr error_;
};

/// Joins the producer on every exit path; finish() also rethrows its error.
template <class Item>
class JoinOnExit {
 public:
  JoinOnExit(ScanQueue<Item>* queue, std::thread* thread) : queue_(queue), thread_(thread) {}
  ~JoinOnExit() {
    if (thread_->joinable()) {
      queue_->cancel();
      thread_->join();
    }
  }
  JoinOnExit(const JoinOnExit&) = delete;
  JoinOnExit& operator=(const JoinOnExit&) = delete;
  void finish() {
    thread_->join();
    if (std::exception_ptr e = queue_->error()) std::rethrow_exception(e);
  }

 private:
  ScanQueue<Item>* queue_;
  std::thread* thread_;
};

}  // namespace steadymap
