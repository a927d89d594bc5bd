#pragma once

// What `window` tells a person (issue 27 item 3): the terminal's lines, window.json and the
// page (twin/sweep_page.html, kind "window": the failure rate of each timing check against
// the setting, every setting simulated with its badge).

#include <filesystem>
#include <string>
#include <vector>

#include "twin/window.h"

namespace sampleline::twin {

/// The checks independent of the key first ("no value of vezin.delay_s in 60-240 s clears
/// sampling rule vezin_speed_at_most_0.6: it does not depend on it"), then the closed forms'
/// window and the simulated one, each edge with the check that limits it.
std::vector<std::string> WindowLines(const WindowResult& w, const WindowOptions& o);

/// window.json and report.html in `dir`.
/// `request` identifies what was asked (window_command.cc): a rerun of another request
/// refuses the folder.
void WriteWindowFiles(const WindowResult& w, const WindowOptions& o, const std::string& version,
                      const std::string& request, const std::filesystem::path& dir);

}  // namespace sampleline::twin
