#include "twin/window_folder.h"

#include <cstdlib>
#include <stdexcept>

#include "twin/run_fingerprint.h"
#include "twin/sweep_point.h"

namespace sampleline::twin {

std::string WindowSettingDirName(const std::string& key, double value) {
  return key + "=" + SweepValueText(value);
}

std::set<double> FinishedWindowSettings(const std::filesystem::path& dir, const std::string& key,
                                        const WindowSettingRequestAt& request_at) {
  std::set<double> finished;
  std::error_code ec;
  const std::string prefix = key + "=";
  for (const auto& entry : std::filesystem::directory_iterator(dir, ec)) {
    const std::string name = entry.path().filename().string();
    const std::filesystem::path file = entry.path() / "results.json";
    if (name.rfind(prefix, 0) != 0 || !std::filesystem::exists(file)) continue;
    const RecordedRun recorded = ReadRecordedRun(file);
    if (!recorded.present) continue;  // unreadable: no result, it runs again
    const std::string text = name.substr(prefix.size());
    char* end = nullptr;
    const double value = std::strtod(text.c_str(), &end);
    const bool named = !text.empty() && *end == '\0' && WindowSettingDirName(key, value) == name;
    const WindowSettingRequest request = named ? request_at(value) : WindowSettingRequest{};
    if (named && !request.fingerprint.empty() && recorded.fingerprint == request.fingerprint) {
      if (!recorded.partial) finished.insert(value);
      continue;
    }
    throw std::invalid_argument(
        dir.string() + " holds setting " + name + " of another configuration (" +
        (request.fingerprint.empty() ? std::string("no setting of this window")
                                     : DescribeDifference(recorded, request.parameters)) +
        "); a window resumes only its own settings: choose another folder with --out DIR, or "
        "add --force to run them again");
  }
  return finished;
}

}  // namespace sampleline::twin
