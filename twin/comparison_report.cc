#include "twin/comparison_report.h"

#include "twin/atomic_file.h"
#include "twin/report.h"

namespace sampleline::twin {

void WriteComparisonReport(const nlohmann::json& comparison, const RunResults& base,
                           const RunResults& whatif, const std::filesystem::path& path) {
  nlohmann::json data;
  data["kind"] = "compare";
  data["comparison"] = comparison;
  data["base_run"] = ReportRunJson(base);
  data["whatif_run"] = ReportRunJson(whatif);
  WriteFileAtomically(path, ReportPage(whatif.scenario + " against " + base.scenario, data));
}

}  // namespace sampleline::twin
