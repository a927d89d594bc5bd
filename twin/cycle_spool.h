#pragma once

// A replicate's per-cycle detail on disk, written as each cycle retires: the pieces of
// results.json (its "cycles" and "timing_checks" arrays), of report.html (the same for
// the page) and the rows of increments.csv, each already in its final bytes. The writers
// (results_json.h, report.h, increments_csv.h) copy them into place, so a long run's outputs are
// byte for byte what a run that kept every record in memory writes, without keeping them.

#include <array>
#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

#include "plant_models/checks/checks.h"
#include "plant_models/stations/cycle_book.h"
#include "twin/cycle_digest.h"

namespace sampleline::twin {

class CycleSpool {
 public:
  enum Part { kResultsCycles, kResultsTiming, kReportCycles, kReportTiming, kIncrementRows };

  /// Files `dir`/.replicate_N.<pid>.<part>.spool (removed with the spool). @throws
  /// std::system_error (or std::runtime_error) when one cannot be created.
  CycleSpool(const std::filesystem::path& dir, int replicate);
  ~CycleSpool();
  CycleSpool(const CycleSpool&) = delete;
  CycleSpool& operator=(const CycleSpool&) = delete;

  void Add(const plant::CycleRecord& cycle, const std::vector<plant::CheckResult>& timing);
  /// Closes the arrays; after it, Copy. @throws std::system_error on a write failure, with
  /// the errno of the first one (ENOSPC: the disk is full).
  void Finish();
  /// The part's bytes (an array's whole value, or the CSV rows) to `out`.
  void Copy(Part part, std::ostream& out) const;

 private:
  struct Stream {
    std::filesystem::path path;
    std::ofstream out;
    std::size_t count = 0;
  };
  int replicate_;
  std::array<Stream, 5> parts_;
  bool finished_ = false;
  const Stream* failed_ = nullptr;  // the first part whose write failed
  int failed_errno_ = 0;
};

/// Feeds each retired cycle to the digest and, when given, the spool.
class CycleStreamer final : public plant::CycleSink {
 public:
  CycleStreamer(CycleDigest& digest, CycleSpool* spool) : digest_(digest), spool_(spool) {}
  void OnCycleRetired(plant::CycleRecord record,
                      std::vector<plant::CheckResult> timing_checks) override;

 private:
  CycleDigest& digest_;
  CycleSpool* spool_;
};

}  // namespace sampleline::twin
