#include "twin/increments_csv.h"

#include <ostream>

#include "twin/atomic_file.h"
#include "twin/cycle_pieces.h"
#include "twin/labels.h"

namespace sampleline::twin {

void WriteIncrementsCsv(const RunResults& r, const std::filesystem::path& path) {
  AtomicFile file(path);
  std::ostream& os = file.stream();
  os << "replicate,cycle,increment,start_s,end_s,speed_m_per_s,sample_kg";
  // Columns per class carry the class label people read everywhere (docs/outputs.md).
  for (const double d : r.class_sizes_mm) os << ",sample_kg " << ClassLabel(d);
  for (const double d : r.class_sizes_mm) os << ",extraction_pct " << ClassLabel(d);
  for (const double d : r.class_sizes_mm) os << ",expected_count " << ClassLabel(d);
  os << "\n";
  for (const auto& rep : r.replicates) {
    if (rep.spool) {
      rep.spool->Copy(CycleSpool::kIncrementRows, os);
      continue;
    }
    for (const auto& c : rep.line.cycles) WriteIncrementRows(os, rep.index, c);
  }
  file.Commit();
}

}  // namespace sampleline::twin
