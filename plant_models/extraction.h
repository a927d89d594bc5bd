#pragma once

// Extraction of a size class (the study's definition):
//
//     E_j = ( m_gs / m_s ) / ( m_gl / m_l ) * 100 %
//
// m_gs: class j in the sample, m_s: sample mass, m_gl: class j in the lot, m_l: lot mass.
// An empty sample (or a class absent from the lot) has no extraction: std::nullopt, never
// 0 % or NaN. A class present in the lot but absent from a non-empty sample has E = 0 %.

#include <optional>
#include <vector>

#include "plant_models/config.h"

namespace sampleline::plant {

using Extraction = std::vector<std::optional<double>>;  // percent, per class

/// @throws std::invalid_argument if the vectors differ in size or hold a negative mass.
Extraction ComputeExtraction(const PerClass& sample_kg, const PerClass& lot_kg);

/// True when at least one class has an extraction.
bool HasExtraction(const Extraction& extraction);

/// The event form (line_events.h): NaN where there is no extraction. For the bus only;
/// tables and reports use the optional form.
PerClass ExtractionOrNaN(const Extraction& extraction);

double Sum(const PerClass& values);

}  // namespace sampleline::plant
