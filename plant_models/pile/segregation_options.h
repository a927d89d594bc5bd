#pragma once

// The segregation field's model options (segregation.h), apart from the field itself: the
// method-of-lines system (segregation_ode.h) shapes its cross-sections by them too.

namespace sampleline::plant {

/// Model options that config.h does not carry (defaults documented in docs/segregation.md).
struct SegregationOptions {
  /// How the pile's cross-section (across the belt) is shaped from a column's volume.
  enum class CrossSection {
    kRepose,      // isosceles triangle at the angle of repose; when it would be wider than
                  // the belt, the belt-wide triangle raised on a belt-wide rectangle
    kRectangular  // belt-wide rectangle (for analytic checks: depth-independent width)
  };
  CrossSection cross_section = CrossSection::kRepose;
  /// Surface speed of the flowing layer during a re-pouring (Transfer, FormHeap), as a
  /// multiple of shear rate * flowing-layer depth (dimensionless). 1: heap-flow
  /// kinematics, the flowing layer's shear rate is the transfer shear rate.
  double pour_surface_speed_ratio = 1.0;
  /// The same while riding the belt (Evolve): the coarse-rich surface creeps towards the
  /// front as the pile rides over the idlers (each idler bump checks the belt-side grains
  /// while the loose top ones run on). Calibrated (docs/segregation.md): with 5 the
  /// default trip puts the plant's "first increments coarse-rich, last almost only fines".
  double belt_surface_speed_ratio = 5.0;
  /// Fraction of each column's volume (its top layers) that forms the surface flowing
  /// layer; the layers below carry the return flow (dimensionless, 0 < f < 1; rounded to
  /// whole layers, at least one of each).
  double flowing_layer_fraction = 0.5;
  /// Depth (in feed mean diameters) below which a column is too thin for grains to pass
  /// each other: its vertical exchange rates are held at those of a column this deep
  /// (percolation flux scaled by depth / this depth, diffusive flux by its square;
  /// dimensionless; 0 turns the scaling off).
  double min_segregating_depth_grains = 2.0;
  /// Mechanism switches (for tests that isolate one term; all on in the plant).
  bool percolation = true;
  bool diffusion = true;
  bool surface_flow = true;
  /// CVODE tolerances on cell masses scaled by the mean cell mass (dimensionless).
  double relative_tolerance = 1e-6;
  double absolute_tolerance = 1e-9;
  /// BDF with the banded direct solver (true), or Adams with fixed-point iteration
  /// (false, the default: the system is not stiff, its step is bounded by the transport
  /// across one cell, and Adams is ~15x cheaper here; docs/segregation.md has figures).
  bool bdf_banded = false;
};

}  // namespace sampleline::plant
