#include "twin/run_fingerprint.h"

#include <cstdio>
#include <fstream>
#include <nlohmann/json.hpp>
#include <stdexcept>

#include "kernel/fnv1a.h"
#include "twin/json_parts.h"

namespace sampleline::twin {
namespace {

using nlohmann::json;

// At most this many differing keys are named; the rest are counted.
constexpr std::size_t kShownDifferences = 8;

const scenarios::ResolvedParameter* Find(const std::vector<scenarios::ResolvedParameter>& list,
                                         const std::string& key) {
  for (const auto& p : list) {
    if (p.key == key) return &p;
  }
  return nullptr;
}

}  // namespace

std::string RunFingerprint(const scenarios::Scenario& ran, bool state_samples) {
  std::string text = "results_schema=" + std::to_string(kResultsSchemaVersion) + "\n" +
                     "state_samples_sent=" + (state_samples ? "yes" : "no") + "\n";
  for (const scenarios::ResolvedParameter& p : scenarios::ExactParameters(ran)) {
    if (p.key == "description") continue;  // free text: decides nothing
    text += p.key + "=" + p.value + "\n";
  }
  char hex[17];
  std::snprintf(
      hex, sizeof hex, "%016llx",
      static_cast<unsigned long long>(kernel::Fnv1a(text)));  // NOLINT(google-runtime-int)
  return hex;
}

RecordedRun ReadRecordedRun(const std::filesystem::path& results_json) {
  RecordedRun r;
  std::ifstream in(results_json, std::ios::binary);
  if (!in) return r;
  // The replicates (every cycle of every replicate) are skipped as they are read.
  const json::parser_callback_t skip_replicates = [](int depth, json::parse_event_t event,
                                                     json& parsed) {
    return !(depth == 1 && event == json::parse_event_t::key && parsed == "replicates");
  };
  try {
    const json j = json::parse(in, skip_replicates);
    r.fingerprint = j.value("fingerprint", "");
    r.parameters = ParametersFromJson(j.at("parameters"));
    if (j.contains("verdict")) r.overall = j["verdict"].value("overall", "");
    r.partial = j.contains("partial") && !j["partial"].is_null();
    r.present = true;
  } catch (const std::exception&) {
    r = RecordedRun{};  // not a results.json of this program
  }
  return r;
}

std::string DescribeDifference(const RecordedRun& recorded,
                               const std::vector<scenarios::ResolvedParameter>& requested) {
  std::string text;
  std::size_t differing = 0;
  auto add = [&](const std::string& key, const std::string& was, const std::string& now) {
    if (++differing <= kShownDifferences)
      text += (text.empty() ? "" : ", ") + key + ": " + was + " -> " + now;
  };
  for (const auto& now : requested) {
    if (now.key == "description") continue;
    const auto* was = Find(recorded.parameters, now.key);
    if (!was) {
      add(now.key, "(none)", now.value);
    } else if (was->value != now.value) {
      add(now.key, was->value, now.value);
    }
  }
  for (const auto& was : recorded.parameters) {
    if (!Find(requested, was.key)) add(was.key, was.value, "(none)");
  }
  if (differing > kShownDifferences)
    text += " and " + std::to_string(differing - kShownDifferences) + " more";
  if (recorded.fingerprint.empty()) {
    return text.empty() ? "written by a version that recorded no fingerprint" : text;
  }
  return text.empty() ? "no value results.json shows differs: the state samples do (with "
                        "state_samples auto they are sent when the run is live or paced), or a "
                        "value beyond the 10 digits shown, or the results' schema version"
                      : text;
}

void RequireSameConfiguration(const std::filesystem::path& dir, const std::string& fingerprint,
                              const std::vector<scenarios::ResolvedParameter>& requested,
                              bool force) {
  const RecordedRun recorded = ReadRecordedRun(dir / "results.json");
  if (!recorded.present || recorded.fingerprint == fingerprint || force) return;
  throw std::invalid_argument(
      dir.string() + " holds the results of another configuration (" +
      DescribeDifference(recorded, requested) +
      "); a run never replaces them silently: choose another folder with --out DIR, or add "
      "--force to replace them");
}

}  // namespace sampleline::twin
