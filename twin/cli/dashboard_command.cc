#include "twin/cli/dashboard_command.h"

#include "messaging/dashboard/dashboard.h"

namespace sampleline::twin {

int RunDashboardCommand(const std::string& lcm_url, const std::string& bind, int port,
                        const std::string& channel_prefix) {
  messaging::dashboard::DashboardOptions options;
  options.lcm_url = lcm_url;
  options.bind_address = bind;
  options.port = port;
  options.channel_prefix = channel_prefix;
  return messaging::dashboard::Run(options);
}

}  // namespace sampleline::twin
