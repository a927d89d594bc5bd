#include "twin/analysis/landing_csv.h"

#include <cmath>
#include <cstdlib>
#include <fstream>
#include <stdexcept>

#include "twin/analysis/csv_fields.h"

namespace sampleline::twin {
namespace {

// No grain lands farther than this from the rigid stream's place: the belts are metres long.
constexpr double kMaxDisplacementM = 100.0;

}  // namespace

std::vector<plant::LandingSample> ReadLandingCsv(const std::filesystem::path& path,
                                                 const plant::MaterialConfig& material,
                                                 double drop_height_m, long long run_offset) {
  std::ifstream in(path);
  if (!in) throw std::invalid_argument(path.string() + ": cannot open the landings");
  std::string text;
  int line = 0;
  if (!std::getline(in, text) || (++line, text != kLandingHeader)) {
    BadCsvField(path, 1, "header", text, std::string("expected '") + kLandingHeader + "'");
  }
  std::vector<plant::LandingSample> out;
  while (std::getline(in, text)) {
    ++line;
    if (text.empty()) continue;
    const std::vector<std::string> f = SplitCsvRow(text);
    if (f.size() != 10) BadCsvField(path, line, "row", text, "expected 10 comma-separated columns");
    const long long seed = CsvInteger(path, line, "seed", f[0]);
    CsvInteger(path, line, "id", f[1]);
    const std::size_t c = CsvSizeClass(path, line, f[2], f[3], material);
    const std::string& fate = f[9];
    if (fate != "on_belt_2" && fate != "splashed" && fate != "spilled") {
      BadCsvField(path, line, "fate", fate, "expected on_belt_2, splashed or spilled");
    }
    if (fate != "on_belt_2") continue;
    const double z1 = CsvNumber(path, line, "z1_m", f[5]);
    const double displacement = CsvNumber(path, line, "displacement_m", f[8]);
    if (std::fabs(displacement) > kMaxDisplacementM) {
      BadCsvField(path, line, "displacement_m", f[8],
                  "expected a displacement within +-100 m (the belts are metres long)");
    }
    if (z1 < -0.5 * drop_height_m) continue;
    out.push_back({run_offset + seed, static_cast<int>(c), displacement});
  }
  return out;
}

}  // namespace sampleline::twin
