#include "twin/cli/dashboard_command.h"

#include <CLI/CLI.hpp>
#include <memory>
#include <string>

#include "messaging/dashboard/dashboard.h"
#include "twin/cli/command_support.h"

namespace sampleline::twin {

Command AddDashboardCommand(CLI::App& app) {
  auto o = std::make_shared<messaging::dashboard::DashboardOptions>();
  o->lcm_url = DefaultLcmUrl();
  o->bind_address = "127.0.0.1";
  o->port = 8080;
  o->channel_prefix = "SAMPLELINE_";
  auto* dash = app.add_subcommand("dashboard", "Serve the live dashboard (127.0.0.1 by default)");
  dash->add_option("--lcm-url", o->lcm_url, "LCM URL to listen on (default: $LCM_DEFAULT_URL)");
  dash->add_option("--port", o->port, "HTTP port")
      ->capture_default_str()
      ->check(CLI::Range(1, 65535));
  dash->add_option("--bind", o->bind_address, "Address to listen on")->capture_default_str();
  dash->add_option("--channel-prefix", o->channel_prefix, "Prefix of the twin's channels")
      ->capture_default_str();
  return {dash, [o] { return messaging::dashboard::Run(*o); }};
}

}  // namespace sampleline::twin
