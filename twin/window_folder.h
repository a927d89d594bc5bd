#pragma once

// What an earlier `window` of the same request left in its folder (issue 27 item 7, "an
// interrupted sweep resumes"; docs/window.md, "Interrupted and resumed"): every setting's
// results.json sits in <key>=<value>/, written last and atomically, so a setting whose
// results.json is complete (not partial, run_partial.h) and carries the fingerprint the
// setting runs with (run_fingerprint.h) is that setting's result, and a rerun takes it
// instead of simulating it again; runs are deterministic, so the window found is the one an
// uninterrupted run finds. A setting of another configuration is never taken, nor replaced
// silently: the folder is refused, as a sweep's is.

#include <filesystem>
#include <functional>
#include <set>
#include <string>
#include <vector>

#include "scenarios/scenario.h"

namespace sampleline::twin {

/// A setting's folder below the window's: "<key>=<value>" (the value to its last bit).
std::string WindowSettingDirName(const std::string& key, double value);

/// How a setting at `value` runs: its fingerprint and its parameters as results.json shows
/// them; an empty fingerprint when `value` is no valid setting.
struct WindowSettingRequest {
  std::string fingerprint;
  std::vector<scenarios::ResolvedParameter> parameters;
};
using WindowSettingRequestAt = std::function<WindowSettingRequest(double value)>;

/// The values whose settings `dir` holds finished for this request. A partial or unreadable
/// results.json is not finished (the setting runs again).
/// @throws std::invalid_argument (exit 2) when a setting holds another configuration's
/// results: which one and how it differs, and the way out (another --out, or --force).
std::set<double> FinishedWindowSettings(const std::filesystem::path& dir, const std::string& key,
                                        const WindowSettingRequestAt& request_at);

}  // namespace sampleline::twin
