#include "twin/cycle_spool.h"

#include <unistd.h>

#include <cerrno>
#include <iomanip>
#include <stdexcept>
#include <system_error>

#include "twin/atomic_file.h"
#include "twin/cycle_pieces.h"
#include "twin/json_stream.h"
#include "twin/labels.h"

namespace sampleline::twin {
namespace {

// results.json: a replicate's members sit at depth 3, their array elements at 4.
constexpr int kResultsElementDepth = 4;

void Pretty(std::ostream& out, std::size_t index, const nlohmann::json& value) {
  const std::string pad(kResultsElementDepth, ' ');
  out << (index == 0 ? "[\n" : ",\n") << pad;
  WriteJsonAt(out, value, kResultsElementDepth);
}

void Compact(std::ostream& out, std::size_t index, const nlohmann::json& value) {
  out << (index == 0 ? "[" : ",") << ScriptSafe(value.dump());
}

}  // namespace

CycleSpool::CycleSpool(const std::filesystem::path& dir, int replicate) : replicate_(replicate) {
  static const char* const kNames[] = {"results_cycles", "results_timing", "report_cycles",
                                       "report_timing", "increments"};
  for (std::size_t k = 0; k < parts_.size(); ++k) {
    Stream& s = parts_[k];
    // The pid keeps two processes' spools apart, whatever folder they are given.
    s.path = dir / (".replicate_" + std::to_string(HumanNumber(replicate)) + "." +
                    std::to_string(getpid()) + "." + kNames[k] + ".spool");
    errno = 0;
    s.out.open(s.path, std::ios::binary | std::ios::trunc);
    if (!s.out) ThrowWriteFailure(s.path, errno);
  }
  parts_[kIncrementRows].out << std::setprecision(10);
}

CycleSpool::~CycleSpool() {
  for (Stream& s : parts_) {
    s.out.close();
    std::error_code ec;
    std::filesystem::remove(s.path, ec);
  }
}

void CycleSpool::Add(const plant::CycleRecord& c, const std::vector<plant::CheckResult>& timing) {
  Pretty(parts_[kResultsCycles].out, parts_[kResultsCycles].count++, ResultsCycleJson(c));
  for (const auto& t : timing) {
    Pretty(parts_[kResultsTiming].out, parts_[kResultsTiming].count++, ResultsCheckJson(t));
    Compact(parts_[kReportTiming].out, parts_[kReportTiming].count++, ReportCheckJson(t));
  }
  Compact(parts_[kReportCycles].out, parts_[kReportCycles].count++, ReportCycleJson(c));
  WriteIncrementRows(parts_[kIncrementRows].out, replicate_, c);
  // The first failed write's errno, taken at once (ENOSPC: the disk is full); Finish throws it.
  for (const Stream& s : parts_) {
    if (!s.out && failed_ == nullptr) {
      failed_ = &s;
      failed_errno_ = errno;
    }
  }
}

void CycleSpool::Finish() {
  if (finished_) return;
  finished_ = true;
  if (failed_ != nullptr) ThrowWriteFailure(failed_->path, failed_errno_);
  for (std::size_t k = 0; k < parts_.size(); ++k) {
    Stream& s = parts_[k];
    const bool compact = k == kReportCycles || k == kReportTiming;
    if (k != kIncrementRows) {
      if (s.count == 0) {
        s.out << "[]";
      } else if (compact) {
        s.out << "]";
      } else {
        s.out << "\n" << std::string(kResultsElementDepth - 1, ' ') << "]";
      }
    }
    errno = 0;
    s.out.flush();
    if (!s.out) ThrowWriteFailure(s.path, errno);
    s.out.close();
  }
}

void CycleSpool::Copy(Part part, std::ostream& out) const {
  if (!finished_) throw std::logic_error("CycleSpool::Copy before Finish");
  const Stream& s = parts_[static_cast<std::size_t>(part)];
  std::ifstream in(s.path, std::ios::binary);
  if (!in) throw std::runtime_error("cannot read " + s.path.string());
  if (in.peek() != std::ifstream::traits_type::eof()) out << in.rdbuf();
}

void CycleStreamer::OnCycleRetired(plant::CycleRecord record,
                                   std::vector<plant::CheckResult> timing_checks) {
  digest_.Add(record, timing_checks);
  if (spool_ != nullptr) spool_->Add(record, timing_checks);
}

}  // namespace sampleline::twin
