#pragma once

// How a person reads the twin's outputs (docs/outputs.md): one label per size class and
// one numbering, the same in the terminal, the report, the CSV files and the file names.
// Cycles, replicates and increments count from 1 for people; the plant model and the LCM
// messages keep their 0-based indices, and these functions are the one place that turns
// one into the other.

#include <string>

namespace sampleline::twin {

/// A class's nominal size as the shortest decimal and " mm": 2.5 -> "2.5 mm",
/// 10 -> "10 mm", 13.3 -> "13.3 mm". The size is rounded to 1e-6 mm first, so that a
/// size that went through metres (0.0063 m * 1e3 = 6.300000000000001) reads as written.
std::string ClassLabel(double size_mm);

/// `value` with `decimals` digits after the point, as the tables print figures:
/// Fixed(12.5, 2) -> "12.50" (iostream's std::fixed).
std::string Fixed(double value, int decimals);

/// `value` in at most `digits` significant digits, as iostream's default format prints it:
/// Significant(0.000125, 2) -> "0.00013", Significant(2.5e-7, 3) -> "2.5e-07".
std::string Significant(double value, int digits);

/// The number a person reads for a 0-based index (cycle, replicate, increment).
inline int HumanNumber(int index) { return index + 1; }

/// "replicate_1.lcmlog": the LCM log of the replicate with 0-based `index`.
std::string ReplicateLogName(int index);

}  // namespace sampleline::twin
