#include "plant_models/pile/pile_body_front.h"

#include <cmath>
#include <stdexcept>

namespace sampleline::plant {

double ExpectedBodyFront(const std::vector<PerClass>& columns, double column_m,
                         const PerClass& particle_kg, double gap_m) {
  if (!(column_m > 0.0 && gap_m > 0.0)) {
    throw std::invalid_argument("pile body front: column length and gap must be > 0");
  }
  std::vector<double> count(columns.size(), 0.0);
  double total = 0.0;
  for (std::size_t i = 0; i < columns.size(); ++i) {
    for (std::size_t c = 0; c < columns[i].size() && c < particle_kg.size(); ++c) {
      count[i] += columns[i][c] / particle_kg[c];
    }
    total += count[i];
  }
  if (total <= 0.0) return 0.0;
  // The median particle: column m, at `median_x`.
  std::size_t m = 0;
  double below = 0.0;
  while (m + 1 < count.size() && below + count[m] < 0.5 * total) below += count[m++];
  const double in_m = count[m] > 0.0 ? (0.5 * total - below) / count[m] : 0.0;
  // Gaps from the median towards the front, column by column, until ln 2 are expected. The
  // rate counts a gap at the grain it follows, so a stretch with no particle at all adds
  // none of its own: a run of empty columns `gap_m` or longer is a gap for certain, and the
  // body ends where it starts (a kernel that only shifts the pile leaves such a run ahead).
  const double want = std::log(2.0);
  double gaps = 0.0;
  double empty_m = 0.0;  // the run of empty columns ahead of the last one with particles
  for (std::size_t k = m + 1; k-- > 0;) {
    const double lambda = count[k] / column_m;  // particles per m
    const double rate = lambda * std::exp(-lambda * gap_m);
    const double stretch = (k == m ? in_m : 1.0) * column_m;  // of column k towards the front
    const double end = column_m * static_cast<double>(k) + (k == m ? in_m * column_m : column_m);
    if (count[k] <= 0.0) {
      empty_m += stretch;
      if (empty_m >= gap_m) return end - stretch + empty_m;
      continue;
    }
    empty_m = 0.0;
    if (gaps + rate * stretch >= want) return end - (want - gaps) / rate;
    gaps += rate * stretch;
  }
  return empty_m;  // the front of the columns, or the first particle behind empty ones
}

}  // namespace sampleline::plant
