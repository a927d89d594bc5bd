#pragma once

// A fixed set of threads with a bounded queue: one budget of the dashboard's server (the
// event streams have one, the page's files and status requests another), so that a flood
// of one kind cannot take the threads of the other (issue 17 item 6).

#include <condition_variable>
#include <cstddef>
#include <deque>
#include <functional>
#include <mutex>
#include <thread>
#include <vector>

namespace sampleline::messaging::dashboard {

class WorkPool {
 public:
  /// `threads` >= 1 workers; at most `queue_capacity` tasks wait beyond the idle workers.
  WorkPool(std::size_t threads, std::size_t queue_capacity);
  ~WorkPool();
  WorkPool(const WorkPool&) = delete;
  WorkPool& operator=(const WorkPool&) = delete;

  /// Runs `task` on a worker, or returns false at once (nothing queued) when every worker
  /// is busy and the queue is full, or after Shutdown().
  bool TryPost(std::function<void()> task);
  /// Runs what is queued, then joins the workers. Idempotent.
  void Shutdown();

  std::size_t threads() const { return threads_.size(); }

 private:
  void Work();

  std::mutex mutex_;
  std::condition_variable wake_;
  std::deque<std::function<void()>> tasks_;
  std::size_t idle_ = 0;
  std::size_t queue_capacity_;
  bool shutdown_ = false;
  std::vector<std::thread> threads_;
};

}  // namespace sampleline::messaging::dashboard
