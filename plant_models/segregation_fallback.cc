// Build-time stand-in for plant_models/segregation.cc, compiled only while that file is
// absent (see CMakeLists.txt): the pile keeps the size make-up it was laid with. It lets
// the line and its tests run before the segregation field lands; it does NOT segregate.

#include <stdexcept>
#include <string>

#include "plant_models/segregation.h"

namespace sampleline::plant {

struct PileSegregation::Impl {
  SegregationParameters parameters;
  SegregationOptions options;
  double length_m = 0.0;
  std::vector<PerClass> columns;
  std::size_t classes = 0;
};

PileSegregation::PileSegregation(const SegregationConfig& config, const MaterialConfig& material)
    : impl_(std::make_unique<Impl>()) {
  if (config.grid_cells <= 0) {
    throw std::invalid_argument("PileSegregation: grid_cells must be > 0");
  }
  impl_->classes = material.classes.size();
  impl_->parameters = ResolveParameters(config, material);
}

PileSegregation::PileSegregation(const SegregationConfig& config, const MaterialConfig& material,
                                 const SegregationOptions& options)
    : PileSegregation(config, material) {
  impl_->options = options;
}

SegregationParameters PileSegregation::ResolveParameters(const SegregationConfig& config,
                                                         const MaterialConfig& /*material*/) {
  SegregationParameters p;
  p.percolation_scale_m = config.percolation_scale_m;
  p.diffusion_scale = config.diffusion_scale;
  p.belt_shear_rate_1_per_s = config.belt_shear_rate_1_per_s;
  p.transfer_shear_rate_1_per_s = config.transfer_shear_rate_1_per_s;
  return p;
}

const SegregationParameters& PileSegregation::parameters() const { return impl_->parameters; }
const SegregationOptions& PileSegregation::options() const { return impl_->options; }
void PileSegregation::FormHeap(double /*duration_s*/) {}

PileSegregation::~PileSegregation() = default;
PileSegregation::PileSegregation(PileSegregation&&) noexcept = default;
PileSegregation& PileSegregation::operator=(PileSegregation&&) noexcept = default;

void PileSegregation::Lay(double length_m, double /*width_m*/,
                          const std::vector<PerClass>& column_mass_kg) {
  if (!(length_m > 0.0) || column_mass_kg.empty()) {
    throw std::invalid_argument("PileSegregation::Lay: need a positive length and columns");
  }
  for (const auto& c : column_mass_kg) {
    if (c.size() != impl_->classes) {
      throw std::invalid_argument("PileSegregation::Lay: a column has the wrong class count");
    }
  }
  impl_->length_m = length_m;
  impl_->columns = column_mass_kg;
}

void PileSegregation::Evolve(double /*duration_s*/, double /*shear_rate_1_per_s*/) {}

double PileSegregation::Transfer(double stretch, double /*transfer_time_s*/) {
  if (!(stretch > 0.0)) throw std::invalid_argument("PileSegregation::Transfer: stretch <= 0");
  impl_->length_m *= stretch;
  return 0.0;
}

double PileSegregation::length_m() const { return impl_->length_m; }
int PileSegregation::columns() const { return static_cast<int>(impl_->columns.size()); }
std::vector<PerClass> PileSegregation::ColumnMass() const { return impl_->columns; }

PerClass PileSegregation::TotalMass() const {
  PerClass total(impl_->classes, 0.0);
  for (const auto& c : impl_->columns) {
    for (std::size_t j = 0; j < total.size(); ++j) total[j] += c[j];
  }
  return total;
}

long PileSegregation::cvode_steps() const { return 0; }

}  // namespace sampleline::plant
