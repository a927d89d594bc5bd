#pragma once

// A retired cycle in each output's own form: its object and its checks' in results.json,
// the same for report.html's data, and its rows of increments.csv. The cycle spool
// (cycle_spool.h) writes them as cycles retire and the writers (results_json.h,
// report.h, increments_csv.h) when the cycles were kept, so both give the same bytes.

#include <nlohmann/json.hpp>
#include <optional>
#include <ostream>
#include <string>
#include <utility>
#include <vector>

#include "plant_models/checks/checks.h"
#include "plant_models/extraction.h"
#include "plant_models/stations/cycle_book.h"

namespace sampleline::twin {

/// One cycle of results.json's "cycles" array; one check of its check arrays.
nlohmann::json ResultsCycleJson(const plant::CycleRecord& cycle);
nlohmann::json ResultsCheckJson(const plant::CheckResult& check);

/// One cycle of the page's data; one check of its check lists (numbers counted from 1).
nlohmann::json ReportCycleJson(const plant::CycleRecord& cycle);
nlohmann::json ReportCheckJson(const plant::CheckResult& check);

/// The increments.csv rows of one cycle.
void WriteIncrementRows(std::ostream& out, int replicate, const plant::CycleRecord& cycle);

/// A figure that may be absent: null when it is.
nlohmann::json OptionalJson(const std::optional<double>& value);
/// An extraction per class: null where a class has none.
nlohmann::json ExtractionJson(const plant::Extraction& extraction);
/// The named figures of a check or an alarm: null where not finite (JSON has no NaN).
nlohmann::json FiguresJson(const std::vector<std::pair<std::string, double>>& figures);

}  // namespace sampleline::twin
