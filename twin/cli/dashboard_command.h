#pragma once

#include <string>

namespace sampleline::twin {

/// `sampleline dashboard`: serves the live page until interrupted. Returns an exit status.
int RunDashboardCommand(const std::string& lcm_url, const std::string& bind, int port,
                        const std::string& channel_prefix);

}  // namespace sampleline::twin
