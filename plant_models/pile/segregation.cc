#include "plant_models/pile/segregation.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>
#include <span>
#include <stdexcept>
#include <string>
#include <utility>

#include "kernel/cvode_integrator.h"
#include "plant_models/pile/segregation_circulation.h"
#include "plant_models/pile/segregation_landing.h"
#include "plant_models/pile/segregation_ode.h"

namespace sampleline::plant {
namespace {

void Require(bool ok, const std::string& what) {
  if (!ok) throw std::invalid_argument("PileSegregation: " + what);
}

void Invariant(bool ok, const char* what) {
  if (!ok) throw std::logic_error(std::string("PileSegregation invariant violated: ") + what);
}

}  // namespace

using segregation_detail::BuildCirculation;
using segregation_detail::MakeSection;
using segregation_detail::PileOdeSystem;
using segregation_detail::Remap;
using segregation_detail::Section;

struct PileSegregation::Impl {
  SegregationConfig config;
  MaterialConfig material;
  SegregationOptions options;
  SegregationParameters params;
  int nx = 0, nz = 0, nc = 0;
  bool laid = false;
  double length_m = 0.0;
  double width_m = 0.0;
  std::vector<double> mass_kg;    // [(i * nz + k) * nc + c]
  std::vector<Section> sections;  // per column
  std::vector<double> layer_z_m;  // per column: nz + 1 layer boundary heights (m)
  long steps = 0;
  PileOdeSystem system;

  int Index(int i, int k, int c) const { return (i * nz + k) * nc + c; }

  // Rebuilds the sections and the layer boundaries from the column masses (volumes).
  // Layers hold equal volumes of their column (so a cell's mass share never changes with
  // the geometry, and no cell is much smaller than the others, which would make the
  // system stiff); in the repose triangle they are thicker towards the apex.
  void BuildGeometry() {
    const double tan_repose = std::tan(material.repose_angle_rad);
    const double dx = length_m / nx;
    sections.assign(nx, Section{});
    layer_z_m.assign(static_cast<std::size_t>(nx) * (nz + 1), 0.0);
    for (int i = 0; i < nx; ++i) {
      double column_kg = 0.0;
      for (int k = 0; k < nz; ++k)
        for (int c = 0; c < nc; ++c) column_kg += mass_kg[Index(i, k, c)];
      const double area_m2 = column_kg / material.bulk_density_kg_per_m3 / dx;
      sections[i] = MakeSection(area_m2, width_m, tan_repose, options.cross_section);
      double* z = &layer_z_m[static_cast<std::size_t>(i) * (nz + 1)];
      for (int k = 0; k < nz; ++k) z[k] = sections[i].HeightBelowArea(area_m2 * k / nz);
      z[0] = 0.0;
      z[nz] = sections[i].Height();
    }
  }

  // A pile of `columns` (one per grid column) over `length`, each column's make-up uniform
  // in depth. The geometry depends only on column totals: each column's mass goes in layer
  // 0 first.
  void Relay(double length, const std::vector<PerClass>& columns) {
    length_m = length;
    std::fill(mass_kg.begin(), mass_kg.end(), 0.0);
    for (int i = 0; i < nx; ++i)
      for (int c = 0; c < nc; ++c) mass_kg[Index(i, 0, c)] = columns[i][c];
    BuildGeometry();
    FillColumnsUniform(columns);
  }

  // Spreads each column's mass equally over its (equal-volume) layers.
  void FillColumnsUniform(const std::vector<PerClass>& column_kg) {
    for (int i = 0; i < nx; ++i)
      for (int k = 0; k < nz; ++k)
        for (int c = 0; c < nc; ++c) mass_kg[Index(i, k, c)] = column_kg[i][c] / nz;
  }

  // Fills the ODE system's geometry for the current pile, and the circulation's volume
  // fluxes for a surface speed of `surface_speed_m_per_s` (0: no circulation).
  void PrepareSystem(double surface_speed_m_per_s) {
    PileOdeSystem& s = system;
    const double dx = length_m / nx;
    double total_kg = 0.0;
    for (double m : mass_kg) total_kg += m;
    const double mean_cell_kg = total_kg / (nx * nz);
    s.dx_m = dx;
    s.mass_scale_per_m3 = material.bulk_density_kg_per_m3 / mean_cell_kg;
    s.occupied.assign(static_cast<std::size_t>(nx) * nz, 0);
    for (int cell = 0; cell < nx * nz; ++cell) {
      double t = 0.0;
      for (int c = 0; c < nc; ++c) t += mass_kg[cell * nc + c];
      s.occupied[cell] = t > 0.0 ? 1 : 0;
    }
    const int nzf = std::max(nz - 1, 0);
    const std::size_t z_faces = static_cast<std::size_t>(nx) * nzf;
    s.z_face_area_m2.assign(z_faces, 0.0);
    s.z_face_gap_m.assign(z_faces, 0.0);
    s.z_face_volume_flux.assign(z_faces, 0.0);
    const double min_depth_m = options.min_segregating_depth_grains * params.mean_diameter_m;
    for (int i = 0; i < nx; ++i) {
      const Section& sec = sections[i];
      const double* z = &layer_z_m[static_cast<std::size_t>(i) * (nz + 1)];
      // A column only a grain or two deep (the pile's toes) has no room for grains to pass
      // each other: its vertical exchange rates are held at those of a column
      // `min_depth_m` deep. Percolation rates go as S0 * rate / depth, so the percolation
      // flux is scaled by thin = depth / min_depth; diffusion rates go as D / depth^2, so
      // the diffusive flux by thin^2. (This also keeps the thinnest cells, which would be
      // the stiffest, from setting the step.)
      const double thin = min_depth_m > 0.0 ? std::min(1.0, sec.Height() / min_depth_m) : 1.0;
      for (int kf = 1; kf < nz; ++kf) {
        const int f = i * nzf + kf - 1;
        s.z_face_area_m2[f] = dx * sec.WidthAt(z[kf]) * thin;
        // Between layer mid-heights, stretched by 1 / thin for the second factor.
        s.z_face_gap_m[f] =
            thin > 0.0 ? 0.5 * (z[kf + 1] - z[kf - 1]) / thin : 0.0;  // unused: area 0
      }
    }
    // x faces between columns (in the terrain-following layers): harmonic mean of the two
    // layers' cross-section areas, so that no flux enters or leaves an empty column.
    std::vector<double> layer_area(static_cast<std::size_t>(nx) * nz, 0.0);
    for (int i = 0; i < nx; ++i) {
      const Section& sec = sections[i];
      const double layer_m2 = sec.AreaBelow(sec.Height()) / nz;
      for (int k = 0; k < nz; ++k) layer_area[i * nz + k] = layer_m2;
    }
    const int nxf = std::max(nx - 1, 0);
    const std::size_t x_faces = static_cast<std::size_t>(nxf) * nz;
    s.x_face_area_m2.assign(x_faces, 0.0);
    s.x_face_volume_flux.assign(x_faces, 0.0);
    for (int ix = 1; ix < nx; ++ix) {
      for (int k = 0; k < nz; ++k) {
        const double a = layer_area[(ix - 1) * nz + k];
        const double b = layer_area[ix * nz + k];
        s.x_face_area_m2[(ix - 1) * nz + k] = (a + b > 0.0) ? 2.0 * a * b / (a + b) : 0.0;
      }
    }
    if (surface_speed_m_per_s > 0.0 && options.surface_flow && nx > 1 && nz > 1) {
      BuildCirculation(system, layer_z_m, nx, nz, FirstFlowingLayer(), surface_speed_m_per_s);
    }
  }

  void Integrate(double duration_s, double shear_rate_1_per_s, double speed_ratio) {
    if (duration_s <= 0.0) return;
    double total_kg = 0.0;
    for (double m : mass_kg) total_kg += m;
    if (total_kg <= 0.0) return;
    PrepareSystem(speed_ratio * shear_rate_1_per_s);
    PileOdeSystem& s = system;
    s.percolation_scale_m = params.percolation_scale_m;
    s.diffusion_scale = params.diffusion_scale;
    s.bulk_shear_rate_1_per_s = shear_rate_1_per_s;
    s.percolation = options.percolation;
    s.diffusion = options.diffusion;
    s.relative_tolerance = options.relative_tolerance;
    s.absolute_tolerance = options.absolute_tolerance;
    s.bdf_banded = options.bdf_banded;
    s.phi.assign(mass_kg.size(), 0.0);
    s.d_mean.assign(static_cast<std::size_t>(nx) * nz, 0.0);
    const double mean_cell_kg = total_kg / (nx * nz);
    std::vector<double> y(mass_kg.size());
    for (std::size_t j = 0; j < y.size(); ++j) y[j] = mass_kg[j] / mean_cell_kg;
    kernel::CvodeIntegrator integrator(s, 0.0, y);
    double t = 0.0;
    while (t < duration_s) t = integrator.Advance(duration_s).t_s;
    steps += integrator.steps_taken();
    const auto out = integrator.state();
    // The fluxes are monotone (upwind), so the exact semi-discrete solution stays >= 0;
    // CVODE may leave a negative of the order of its absolute tolerance, nothing more.
    double lowest = 0.0;
    for (std::size_t j = 0; j < y.size(); ++j) {
      mass_kg[j] = out[j] * mean_cell_kg;
      lowest = std::min(lowest, out[j]);
    }
    Invariant(lowest >= -1e3 * options.absolute_tolerance,
              "a cell mass went negative beyond the integration tolerance");
    if (lowest < 0.0) ClearNegativeCells();
  }

  // A negative cell within the tolerance is set to 0 and its class's largest cell gives
  // up the same mass: every class keeps its total, and every cell holds a mass >= 0 for
  // what reads the field (RealisePile draws particles from it).
  void ClearNegativeCells() {
    const std::size_t classes = static_cast<std::size_t>(nc);
    for (std::size_t c = 0; c < classes; ++c) {
      double debt = 0.0;
      std::size_t largest = c;
      for (std::size_t j = c; j < mass_kg.size(); j += classes) {
        if (mass_kg[j] > mass_kg[largest]) largest = j;
        if (mass_kg[j] < 0.0) debt -= mass_kg[j];
      }
      // A class with (almost) no mass has nowhere to take the debt from; it stays as is.
      if (debt == 0.0 || mass_kg[largest] < debt) continue;
      for (std::size_t j = c; j < mass_kg.size(); j += classes)
        mass_kg[j] = std::max(mass_kg[j], 0.0);
      mass_kg[largest] -= debt;
    }
  }

  double PileVolume() const {
    double total_kg = 0.0;
    for (double m : mass_kg) total_kg += m;
    return total_kg / material.bulk_density_kg_per_m3;
  }

  // Each particle of a pour runs down the new pile's slope once and then rests in the
  // heap: the pour's flowing-layer physics lasts the slope run time
  // (h_max / tan(repose)) / u_s, u_s = ratio * shear rate * flowing depth of the highest
  // column, or the pour's duration if shorter. Infinite when nothing flows.
  double PourRunTime() const {
    const double tan_repose = std::tan(material.repose_angle_rad);
    int tallest = -1;
    for (int i = 0; i < nx; ++i)
      if (tallest < 0 || sections[i].Height() > sections[tallest].Height()) tallest = i;
    if (tallest < 0 || nz < 2) return std::numeric_limits<double>::infinity();
    const double* z = &layer_z_m[static_cast<std::size_t>(tallest) * (nz + 1)];
    const double depth_m = z[nz] - z[FirstFlowingLayer()];
    const double speed_m_per_s =
        options.pour_surface_speed_ratio * params.transfer_shear_rate_1_per_s * depth_m;
    if (!(speed_m_per_s > 0.0)) return std::numeric_limits<double>::infinity();
    return z[nz] / tan_repose / speed_m_per_s;
  }

  int FirstFlowingLayer() const {
    return std::clamp(static_cast<int>(std::lround((1.0 - options.flowing_layer_fraction) * nz)), 1,
                      std::max(nz - 1, 1));
  }

  void Pour(double duration_s) {
    if (!config.enabled || duration_s <= 0.0) return;
    const double run_s = std::min(duration_s, PourRunTime());
    Integrate(run_s, params.transfer_shear_rate_1_per_s, options.pour_surface_speed_ratio);
  }

  void RequireLaid(const char* what) const {
    if (!laid) throw std::logic_error(std::string("PileSegregation::") + what + " before Lay");
  }
};

PileSegregation::PileSegregation(const SegregationConfig& config, const MaterialConfig& material)
    : PileSegregation(config, material, SegregationOptions{}) {}

PileSegregation::PileSegregation(const SegregationConfig& config, const MaterialConfig& material,
                                 const SegregationOptions& options)
    : impl_(std::make_unique<Impl>()) {
  Require(config.grid_cells >= 1,
          "segregation.grid_cells must be >= 1, got " + std::to_string(config.grid_cells));
  Require(config.grid_layers >= 1,
          "segregation.grid_layers must be >= 1, got " + std::to_string(config.grid_layers));
  Require(std::isfinite(material.bulk_density_kg_per_m3) && material.bulk_density_kg_per_m3 > 0.0,
          "material.bulk_density_kg_per_m3 must be > 0");
  Require(material.repose_angle_rad > 0.0 && material.repose_angle_rad < std::numbers::pi / 2.0,
          "material.repose_angle_rad must be in (0, pi/2), got " +
              std::to_string(material.repose_angle_rad));
  Require(options.flowing_layer_fraction > 0.0 && options.flowing_layer_fraction < 1.0,
          "options.flowing_layer_fraction must be in (0, 1)");
  Require(
      std::isfinite(options.pour_surface_speed_ratio) && options.pour_surface_speed_ratio >= 0.0,
      "options.pour_surface_speed_ratio must be >= 0");
  Require(
      std::isfinite(options.belt_surface_speed_ratio) && options.belt_surface_speed_ratio >= 0.0,
      "options.belt_surface_speed_ratio must be >= 0");
  Require(options.relative_tolerance > 0.0 && options.absolute_tolerance > 0.0,
          "options tolerances must be > 0");
  Impl& m = *impl_;
  m.params = ResolveParameters(config, material);
  m.config = config;
  m.material = material;
  m.options = options;
  m.nx = config.grid_cells;
  m.nz = config.grid_layers;
  m.nc = static_cast<int>(material.classes.size());
  PileOdeSystem& s = m.system;
  s.nx = m.nx;
  s.nz = m.nz;
  s.nc = m.nc;
  std::vector<double> diameters_m(static_cast<std::size_t>(m.nc));
  for (int c = 0; c < m.nc; ++c) diameters_m[c] = material.classes[c].diameter_m;
  s.SetDiameters(std::move(diameters_m));
  m.mass_kg.assign(static_cast<std::size_t>(m.nx) * m.nz * m.nc, 0.0);
}

PileSegregation::~PileSegregation() = default;
PileSegregation::PileSegregation(PileSegregation&&) noexcept = default;
PileSegregation& PileSegregation::operator=(PileSegregation&&) noexcept = default;

const SegregationParameters& PileSegregation::parameters() const { return impl_->params; }
const SegregationOptions& PileSegregation::options() const { return impl_->options; }

void PileSegregation::Lay(double length_m, double width_m,
                          const std::vector<PerClass>& column_mass_kg) {
  Impl& m = *impl_;
  Require(std::isfinite(length_m) && length_m > 0.0,
          "Lay: length_m must be > 0, got " + std::to_string(length_m));
  Require(std::isfinite(width_m) && width_m > 0.0,
          "Lay: width_m must be > 0, got " + std::to_string(width_m));
  Require(!column_mass_kg.empty(), "Lay: column_mass_kg is empty");
  for (std::size_t j = 0; j < column_mass_kg.size(); ++j) {
    Require(static_cast<int>(column_mass_kg[j].size()) == m.nc,
            "Lay: column " + std::to_string(j) + " has " +
                std::to_string(column_mass_kg[j].size()) + " classes, expected " +
                std::to_string(m.nc));
    for (double v : column_mass_kg[j])
      Require(std::isfinite(v) && v >= 0.0,
              "Lay: column " + std::to_string(j) + " has a negative or non-finite mass");
  }
  // Remap the input columns onto the grid columns (conservative, piecewise constant).
  const int n_in = static_cast<int>(column_mass_kg.size());
  std::vector<double> from_edges(n_in + 1), to_edges(m.nx + 1);
  for (int j = 0; j <= n_in; ++j) from_edges[j] = static_cast<double>(j) / n_in;
  for (int i = 0; i <= m.nx; ++i) to_edges[i] = static_cast<double>(i) / m.nx;
  std::vector<double> in(static_cast<std::size_t>(n_in) * m.nc);
  for (int j = 0; j < n_in; ++j)
    for (int c = 0; c < m.nc; ++c) in[j * m.nc + c] = column_mass_kg[j][c];
  std::vector<double> out(static_cast<std::size_t>(m.nx) * m.nc);
  Remap(from_edges, to_edges, in, out, m.nc);
  std::vector<PerClass> columns(m.nx, PerClass(m.nc, 0.0));
  for (int i = 0; i < m.nx; ++i)
    for (int c = 0; c < m.nc; ++c) columns[i][c] = out[i * m.nc + c];

  m.width_m = width_m;
  m.Relay(length_m, columns);
  m.laid = true;
}

void PileSegregation::Evolve(double duration_s, double shear_rate_1_per_s) {
  Impl& m = *impl_;
  m.RequireLaid("Evolve");
  Require(std::isfinite(duration_s) && duration_s >= 0.0,
          "Evolve: duration_s must be >= 0, got " + std::to_string(duration_s));
  Require(std::isfinite(shear_rate_1_per_s) && shear_rate_1_per_s >= 0.0,
          "Evolve: shear_rate_1_per_s must be >= 0, got " + std::to_string(shear_rate_1_per_s));
  if (!m.config.enabled) return;
  m.Integrate(duration_s, shear_rate_1_per_s, m.options.belt_surface_speed_ratio);
}

double PileSegregation::Transfer(double stretch, double transfer_time_s) {
  Impl& m = *impl_;
  m.RequireLaid("Transfer");
  Require(std::isfinite(stretch) && stretch > 0.0,
          "Transfer: stretch must be > 0, got " + std::to_string(stretch));
  Require(std::isfinite(transfer_time_s) && transfer_time_s >= 0.0,
          "Transfer: transfer_time_s must be >= 0, got " + std::to_string(transfer_time_s));
  // New length; the cross-sections shrink by the stretch. Every cell keeps its mass: the
  // layers hold equal volumes of their column before and after.
  m.length_m *= stretch;
  const LandingKernel kernel = LandingKernel::FromConfig(m.config);
  if (!m.config.enabled || !kernel.Active()) {
    m.BuildGeometry();
    m.Pour(transfer_time_s);
    return 0.0;
  }
  std::vector<double> diameters_m;
  for (const SizeClass& c : m.material.classes) diameters_m.push_back(c.diameter_m);
  const LandedPile landed =
      LandColumns(ColumnMass(), m.length_m, diameters_m, m.params.mean_diameter_m, kernel);
  m.Relay(landed.length_m, landed.columns);
  return landed.front_advance_m;
}

void PileSegregation::FormHeap(double duration_s) {
  Impl& m = *impl_;
  m.RequireLaid("FormHeap");
  Require(std::isfinite(duration_s) && duration_s >= 0.0,
          "FormHeap: duration_s must be >= 0, got " + std::to_string(duration_s));
  m.Pour(duration_s);
}

double PileSegregation::length_m() const { return impl_->length_m; }
int PileSegregation::columns() const { return impl_->nx; }
int PileSegregation::layers() const { return impl_->nz; }

std::vector<PerClass> PileSegregation::ColumnMass() const {
  const Impl& m = *impl_;
  std::vector<PerClass> out(m.nx, PerClass(m.nc, 0.0));
  for (int i = 0; i < m.nx; ++i)
    for (int k = 0; k < m.nz; ++k)
      for (int c = 0; c < m.nc; ++c) out[i][c] += m.mass_kg[m.Index(i, k, c)];
  return out;
}

PerClass PileSegregation::CellMass(int column, int layer) const {
  const Impl& m = *impl_;
  Invariant(column >= 0 && column < m.nx && layer >= 0 && layer < m.nz,
            "CellMass index out of range");
  PerClass out(m.nc);
  for (int c = 0; c < m.nc; ++c) out[c] = m.mass_kg[m.Index(column, layer, c)];
  return out;
}

PerClass PileSegregation::TotalMass() const {
  const Impl& m = *impl_;
  PerClass out(m.nc, 0.0);
  for (std::size_t j = 0; j < m.mass_kg.size(); ++j) out[j % m.nc] += m.mass_kg[j];
  return out;
}

double PileSegregation::ColumnHeight(int column) const {
  const Impl& m = *impl_;
  Invariant(column >= 0 && column < m.nx, "ColumnHeight index out of range");
  if (!m.laid) return 0.0;
  return m.sections[column].Height();
}

std::vector<double> PileSegregation::ClassMeanPosition() const {
  const Impl& m = *impl_;
  const auto columns = ColumnMass();
  const double dx = m.length_m / m.nx;
  std::vector<double> out(m.nc, std::numeric_limits<double>::quiet_NaN());
  for (int c = 0; c < m.nc; ++c) {
    double mass = 0.0, moment = 0.0;
    for (int i = 0; i < m.nx; ++i) {
      mass += columns[i][c];
      moment += columns[i][c] * (i + 0.5) * dx;
    }
    if (mass > 0.0) out[c] = moment / mass;
  }
  return out;
}

double PileSegregation::PourRunTime() const {
  impl_->RequireLaid("PourRunTime");
  return impl_->PourRunTime();
}

long PileSegregation::cvode_steps() const { return impl_->steps; }

}  // namespace sampleline::plant
