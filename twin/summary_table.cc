#include "twin/summary_table.h"

#include <iomanip>
#include <optional>
#include <string>

#include "plant_models/expected_counts.h"
#include "twin/labels.h"

namespace sampleline::twin {

void PrintSummaryTable(const RunResults& r, std::ostream& out) {
  const std::size_t classes = r.class_sizes_mm.size();
  constexpr int kLabel = 16, kCol = 11;
  auto cell = [&](const std::string& s) { out << std::setw(kCol) << s; };
  out << "Extraction per size class (%), composite of each replicate, target 100 %\n";
  out << std::left << std::setw(kLabel) << "" << std::right;
  for (std::size_t j = 0; j < classes; ++j) cell(ClassLabel(r.class_sizes_mm[j]));
  out << "\n";
  auto row = [&](const std::string& label, auto value) {
    out << std::left << std::setw(kLabel) << label << std::right;
    for (std::size_t j = 0; j < classes; ++j) cell(value(j));
    out << "\n";
  };
  std::string none = "-";  // no extraction: never 0 or NaN
  for (const auto& rep : r.replicates) {
    row("replicate " + std::to_string(rep.index + 1), [&](std::size_t j) {
      return j < rep.composite_pct.size() && rep.composite_pct[j] ? Fixed(*rep.composite_pct[j], 2)
                                                                  : none;
    });
  }
  auto stat = [&](auto get) {
    return [&r, get, &none](std::size_t j) {
      const auto& s = r.class_stats[j].stats;
      if (!s) return none;
      const std::optional<double> v = get(*s);
      return v ? Fixed(*v, 2) : none;
    };
  };
  row("target", [](std::size_t) { return std::string("100.00"); });
  row("mean", stat([](const plant::ReplicateStats& s) { return std::optional<double>(s.mean); }));
  row("95% half-width", stat([](const plant::ReplicateStats& s) { return s.half_width; }));
  bool truncated = false;
  for (const auto& cs : r.class_stats)
    truncated = truncated || (cs.stats && cs.stats->low_truncated());
  row("lower limit", [&](std::size_t j) {
    const auto& s = r.class_stats[j].stats;
    if (!s || !s->low()) return none;
    return Fixed(*s->low(), 2) + (s->low_truncated() ? "*" : "");
  });
  row("upper limit", stat([](const plant::ReplicateStats& s) { return s.high(); }));
  row("std deviation", stat([](const plant::ReplicateStats& s) { return s.stddev; }));
  row("variance", stat([](const plant::ReplicateStats& s) { return s.variance; }));
  // Particles a replicate's composite expects (plant_models/expected_counts.h); "?" marks an
  // unresolved class, whose extraction above is mostly counting noise.
  row("expected count", [&](std::size_t j) {
    const ClassStats& cs = r.class_stats[j];
    return Fixed(cs.expected_count, 1) + (cs.unresolved ? "?" : "");
  });
  for (std::size_t j = 0; j < classes; ++j) {
    const ClassStats& cs = r.class_stats[j];
    if (!cs.unresolved) continue;
    out << "? unresolved: " << ClassLabel(r.class_sizes_mm[j]) << " expects "
        << Fixed(cs.expected_count, 2) << " particles in a replicate's composite, under "
        << Fixed(plant::kResolvedCount, 0)
        << " (a Poisson count of 5 varies by 45 %): its extraction is counting noise; ";
    if (cs.cycles_to_resolve > 0) {
      out << cs.cycles_to_resolve << " cycles a replicate (--cycles) or "
          << cs.replicates_to_resolve << " replicates pooled would expect 5\n";
    } else {
      out << "none is expected at all\n";
    }
  }
  if (truncated) {
    out << "* cut at 0 %: the t-interval reached below 0, and an extraction cannot be "
           "negative\n";
  }
}

}  // namespace sampleline::twin
