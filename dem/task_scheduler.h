#pragma once

// Our own Bullet task scheduler (docs/platform-notes.md: the Debian build ships none).
//
// Debian's libLinearMath 3.24 is built without BT_THREADSAFE: its btParallelFor calls the
// loop body directly and never reaches the installed scheduler (checked by disassembly,
// see docs/dem.md), so Bullet's own loops stay serial whatever we install. The scheduler is
// still installed with btSetTaskScheduler (a thread-safe Bullet build would use it as is),
// and the particle stage runs its own per-step loops (adhesion, penetration checks,
// classification) through it.
//
// Determinism: the range is cut into one contiguous chunk per thread (chunk k always runs
// on worker k), and parallelSum adds the chunk sums in chunk order, so a result never
// depends on thread timing.

#include <condition_variable>
#include <cstdint>
#include <exception>
#include <functional>
#include <mutex>
#include <thread>
#include <vector>

#include "LinearMath/btThreads.h"

namespace sampleline::dem {

class DemTaskScheduler : public btITaskScheduler {
 public:
  /// @throws std::invalid_argument unless 1 <= threads <= 64.
  explicit DemTaskScheduler(int threads);
  ~DemTaskScheduler() override;
  DemTaskScheduler(const DemTaskScheduler&) = delete;
  DemTaskScheduler& operator=(const DemTaskScheduler&) = delete;

  int getMaxNumThreads() const override { return kMaxThreads; }
  int getNumThreads() const override { return threads_; }
  /// Thread count is fixed at construction (results depend on it); this only checks.
  void setNumThreads(int num_threads) override;
  void parallelFor(int begin, int end, int grain_size, const btIParallelForBody& body) override;
  btScalar parallelSum(int begin, int end, int grain_size, const btIParallelSumBody& body) override;

  /// Convenience: fn(chunk_begin, chunk_end, chunk_index) over [begin, end).
  void ForChunks(int begin, int end, const std::function<void(int, int, int)>& fn);

  static constexpr int kMaxThreads = 64;

 private:
  void WorkerLoop(int index);
  void RunChunks(int begin, int end, const std::function<void(int, int, int)>& fn);

  int threads_;
  std::vector<std::thread> workers_;
  std::mutex mutex_;
  std::condition_variable start_cv_;
  std::condition_variable done_cv_;
  std::uint64_t generation_ = 0;
  int pending_ = 0;
  bool stop_ = false;
  int job_begin_ = 0;
  int job_end_ = 0;
  const std::function<void(int, int, int)>* job_ = nullptr;
  std::vector<std::exception_ptr> errors_;
};

}  // namespace sampleline::dem
