#include "plant_models/pile/pile.h"

namespace sampleline::plant {

PileField::PileField(const LineConfig& config, bool segregate, PileTripCache* trips) {
  if (!segregate) return;
  segregation_ = std::make_unique<PileSegregation>(config.belts.segregation, config.material);
  if (trips != nullptr) {
    trips_ = trips;
    key_.emplace(config.belts.segregation, config.material, segregation_->options());
  }
}

void PileField::Lay(double length_m, double width_m, const std::vector<PerClass>& columns,
                    double heap_s) {
  if (key_) {
    key_->AddLay(length_m, width_m, columns, heap_s);
    noted_.push_back({Operation::Kind::kLay, length_m, width_m, heap_s, columns});
    field_.reset();
  } else if (segregation_) {
    segregation_->Lay(length_m, width_m, columns);
    if (heap_s > 0.0) segregation_->FormHeap(heap_s);
  } else {
    length_m_ = length_m;
    columns_ = columns;
  }
}

void PileField::Evolve(double duration_s, double shear_rate_per_s) {
  if (!segregation_ || !(duration_s > 0.0)) return;
  if (key_) {
    key_->AddEvolve(duration_s, shear_rate_per_s);
    noted_.push_back({Operation::Kind::kEvolve, duration_s, shear_rate_per_s, 0.0, {}});
    field_.reset();
    return;
  }
  segregation_->Evolve(duration_s, shear_rate_per_s);
}

double PileField::Transfer(double stretch, double transfer_s) {
  if (!segregation_) {
    length_m_ *= stretch;
    return 0.0;
  }
  if (!key_) return segregation_->Transfer(stretch, transfer_s);
  key_->AddTransfer(stretch, transfer_s);
  noted_.push_back({Operation::Kind::kTransfer, stretch, transfer_s, 0.0, {}});
  field_.reset();
  const std::string question = key_->Question('A');
  if (const auto known = trips_->Find(question)) return known->landing_advance_m;
  RunNoted();
  PileTripCache::Outcome answer;
  answer.landing_advance_m = advance_m_;
  trips_->Insert(question, std::move(answer));
  return advance_m_;
}

void PileField::RunNoted() const {
  for (; run_ < noted_.size(); ++run_) {
    const Operation& op = noted_[run_];
    switch (op.kind) {
      case Operation::Kind::kLay:
        segregation_->Lay(op.a, op.b, op.columns);
        if (op.heap_s > 0.0) segregation_->FormHeap(op.heap_s);
        break;
      case Operation::Kind::kEvolve:
        segregation_->Evolve(op.a, op.b);
        break;
      case Operation::Kind::kTransfer:
        advance_m_ = segregation_->Transfer(op.a, op.b);
        break;
    }
  }
}

const PileTripCache::Outcome& PileField::Field() const {
  if (field_) return *field_;
  const std::string question = key_->Question('F');
  field_ = trips_->Find(question);
  if (field_) return *field_;
  RunNoted();
  PileTripCache::Outcome f;
  f.landing_advance_m = advance_m_;
  f.length_m = segregation_->length_m();
  f.columns = segregation_->columns();
  f.layers = segregation_->layers();
  for (int i = 0; i < f.columns; ++i) {
    for (int k = 0; k < f.layers; ++k) {
      const PerClass cell = segregation_->CellMass(i, k);
      f.classes = static_cast<int>(cell.size());
      f.cells_kg.insert(f.cells_kg.end(), cell.begin(), cell.end());
    }
  }
  trips_->Insert(question, f);
  field_ = std::make_shared<const PileTripCache::Outcome>(std::move(f));
  return *field_;
}

double PileField::Length() const {
  if (key_) return Field().length_m;
  return segregation_ ? segregation_->length_m() : length_m_;
}

std::vector<PerClass> PileField::Columns() const {
  if (!segregation_) return columns_;
  RunNoted();  // an observed line's profiles only: the cache answers the discharge
  return segregation_->ColumnMass();
}

PileCells PileField::Cells() const {
  if (!segregation_) {
    PileCells out;
    for (const PerClass& column : columns_) out.push_back({column});
    return out;
  }
  if (key_) {
    const PileTripCache::Outcome& f = Field();
    PileCells out(static_cast<std::size_t>(f.columns));
    auto cell = f.cells_kg.begin();
    for (auto& column : out) {
      for (int k = 0; k < f.layers; ++k, cell += f.classes)
        column.emplace_back(cell, cell + f.classes);
    }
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
