#include "dem/task_scheduler.h"

#include <stdexcept>
#include <string>

namespace sampleline::dem {

DemTaskScheduler::DemTaskScheduler(int threads)
    : btITaskScheduler("sampleline_dem"), threads_(threads) {
  if (threads < 1 || threads > kMaxThreads) {
    throw std::invalid_argument("DemTaskScheduler: threads must be in [1, 64], got " +
                                std::to_string(threads));
  }
  errors_.resize(static_cast<std::size_t>(threads));
  for (int i = 1; i < threads; ++i) workers_.emplace_back([this, i] { WorkerLoop(i); });
}

DemTaskScheduler::~DemTaskScheduler() {
  {
    std::lock_guard<std::mutex> lock(mutex_);
    stop_ = true;
  }
  start_cv_.notify_all();
  for (auto& w : workers_) w.join();
}

void DemTaskScheduler::setNumThreads(int num_threads) {
  if (num_threads != threads_) {
    throw std::invalid_argument(
        "DemTaskScheduler: the thread count is fixed at construction (results depend on it)");
  }
}

void DemTaskScheduler::WorkerLoop(int index) {
  std::uint64_t seen = 0;
  for (;;) {
    const std::function<void(int, int, int)>* job = nullptr;
    int begin = 0;
    int end = 0;
    {
      std::unique_lock<std::mutex> lock(mutex_);
      start_cv_.wait(lock, [&] { return stop_ || generation_ != seen; });
      if (stop_) return;
      seen = generation_;
      job = job_;
      begin = job_begin_;
      end = job_end_;
    }
    const int n = end - begin;
    const int b = begin + static_cast<int>(static_cast<std::int64_t>(n) * index / threads_);
    const int e = begin + static_cast<int>(static_cast<std::int64_t>(n) * (index + 1) / threads_);
    try {
      if (b < e) (*job)(b, e, index);
    } catch (...) {
      errors_[static_cast<std::size_t>(index)] = std::current_exception();
    }
    {
      std::lock_guard<std::mutex> lock(mutex_);
      if (--pending_ == 0) done_cv_.notify_one();
    }
  }
}

void DemTaskScheduler::RunChunks(int begin, int end, const std::function<void(int, int, int)>& fn) {
  if (end <= begin) return;
  if (threads_ == 1) {
    fn(begin, end, 0);
    return;
  }
  {
    std::lock_guard<std::mutex> lock(mutex_);
    job_ = &fn;
    job_begin_ = begin;
    job_end_ = end;
    pending_ = threads_ - 1;
    ++generation_;
  }
  start_cv_.notify_all();
  const int n = end - begin;
  const int e0 = begin + static_cast<int>(static_cast<std::int64_t>(n) / threads_);
  try {
    if (begin < e0) fn(begin, e0, 0);
  } catch (...) {
    errors_[0] = std::current_exception();
  }
  {
    std::unique_lock<std::mutex> lock(mutex_);
    done_cv_.wait(lock, [&] { return pending_ == 0; });
    job_ = nullptr;
  }
  for (auto& error : errors_) {
    if (error) {
      std::exception_ptr e = error;
      for (auto& other : errors_) other = nullptr;
      std::rethrow_exception(e);
    }
  }
}

void DemTaskScheduler::ForChunks(int begin, int end, const std::function<void(int, int, int)>& fn) {
  RunChunks(begin, end, fn);
}

void DemTaskScheduler::parallelFor(int begin, int end, int /*grain_size*/,
                                   const btIParallelForBody& body) {
  RunChunks(begin, end, [&body](int b, int e, int) { body.forLoop(b, e); });
}

btScalar DemTaskScheduler::parallelSum(int begin, int end, int /*grain_size*/,
                                       const btIParallelSumBody& body) {
  std::vector<btScalar> sums(static_cast<std::size_t>(threads_), static_cast<btScalar>(0));
  RunChunks(begin, end, [&](int b, int e, int chunk) {
    sums[static_cast<std::size_t>(chunk)] = body.sumLoop(b, e);
  });
  btScalar total = 0;
  for (btScalar s : sums) total += s;  // fixed order: deterministic
  return total;
}

}  // namespace sampleline::dem
