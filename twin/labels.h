#pragma once

// How a person reads the twin's outputs (docs/outputs.md): one label per size class and
// one numbering, the same in the terminal, the report, the CSV files and the file names.
// Cycles, replicates and increments count from 1 for people; the plant model and the LCM
// messages keep their 0-based indices, and these functions are the one place that turns
// one into the other.

#include <string>

#include "plant_models/number_text.h"

namespace sampleline::twin {

/// A class's nominal size as the shortest decimal and " mm": 2.5 -> "2.5 mm",
/// 10 -> "10 mm", 13.3 -> "13.3 mm". The size is rounded to 1e-6 mm first, so that a
/// size that went through metres (0.0063 m * 1e3 = 6.300000000000001) reads as written.
std::string ClassLabel(double size_mm);

/// The number formats (plant_models/number_text.h), by their names here too.
using plant::Fixed;
using plant::Significant;

/// The number a person reads for a 0-based index (cycle, replicate, increment).
inline int HumanNumber(int index) { return index + 1; }

/// "replicate_1.lcmlog": the LCM log of the replicate with 0-based `index`.
std::string ReplicateLogName(int index);

}  // namespace sampleline::twin
