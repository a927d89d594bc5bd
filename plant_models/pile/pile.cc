#include "plant_models/pile/pile.h"

namespace sampleline::plant {

PileField::PileField(const LineConfig& config, bool segregate) {
  if (segregate) {
    segregation_ = std::make_unique<PileSegregation>(config.belts.segregation, config.material);
  }
}

void PileField::Lay(double length_m, double width_m, const std::vector<PerClass>& columns,
                    double heap_s) {
  if (segregation_) {
    segregation_->Lay(length_m, width_m, columns);
    if (heap_s > 0.0) segregation_->FormHeap(heap_s);
  } else {
    length_m_ = length_m;
    columns_ = columns;
  }
}

void PileField::Evolve(double duration_s, double shear_rate_per_s) {
  if (segregation_ && duration_s > 0.0) segregation_->Evolve(duration_s, shear_rate_per_s);
}

double PileField::Transfer(double stretch, double transfer_s) {
  if (segregation_) return segregation_->Transfer(stretch, transfer_s);
  length_m_ *= stretch;
  return 0.0;
}

double PileField::Length() const { return segregation_ ? segregation_->length_m() : length_m_; }

std::vector<PerClass> PileField::Columns() const {
  return segregation_ ? segregation_->ColumnMass() : columns_;
}

PileCells PileField::Cells() const {
  if (!segregation_) {
    PileCells out;
    for (const PerClass& column : columns_) out.push_back({column});
    return out;
  }
  PileCells out(static_cast<std::size_t>(segregation_->columns()));
  for (int i = 0; i < segregation_->columns(); ++i) {
    for (int k = 0; k < segregation_->layers(); ++k) {
      out[static_cast<std::size_t>(i)].push_back(segregation_->CellMass(i, k));
    }
  }
  return out;
}

}  // namespace sampleline::plant
