#pragma once

// A sweep's point k: its folder's name and its scenario. A one-parameter sweep's point is
// "<parameter>=<value>"; a grid's (the sweep file's `by:`) "<parameter>=<value>,
// <parameter_2>=<value_2>" without the space, the first parameter's values outer.

#include <cstddef>
#include <string>

#include "scenarios/scenario.h"

namespace sampleline::twin {

/// A swept value to 10 digits, or to as many as it takes to read back as itself: distinct
/// values never share a folder or look alike in sweep.csv (30 and 30.00000000001 did).
std::string SweepValueText(double value);

/// The schema's unit of `key` ("s", "cm/s"; "" : dimensionless or unknown).
std::string ParameterUnit(const std::string& key);

/// Point k's folder below the sweep's.
std::string PointDirName(const scenarios::SweepSpec& spec, std::size_t k);

/// Point k's scenario: the base with the swept value(s). Every point uses the sweep's seed,
/// so every point sees the same replicate seeds and the points differ only in the swept
/// parameters (common random numbers).
scenarios::Scenario PointScenario(const scenarios::SweepSpec& spec, std::size_t k);

}  // namespace sampleline::twin
