// sampleline-dashboard: the dashboard on its own (the same as `sampleline dashboard`), a
// program of the command line (twin/cli) so that CLI11 stays there.

#include <CLI/CLI.hpp>

#include "messaging/dashboard/dashboard.h"

int main(int argc, char** argv) {
  namespace dash = sampleline::messaging::dashboard;
  dash::DashboardOptions options;
  CLI::App app("sampleline live dashboard: follows a twin's LCM channels in a browser");
  app.add_option("--lcm-url", options.lcm_url,
                 "LCM URL (udpm://..., or file://LOG?speed=K for a recorded run); default: "
                 "LCM_DEFAULT_URL, else LCM's multicast default");
  app.add_option("--port", options.port, "TCP port of the page (0: any free port)")
      ->capture_default_str();
  app.add_option("--bind", options.bind_address, "address to listen on")->capture_default_str();
  app.add_option("--channel-prefix", options.channel_prefix, "prefix of the twin's channels")
      ->capture_default_str();
  app.add_option("--assets", options.asset_dir,
                 "serve the page's files from this directory first (page development)");
  app.add_option("--client-queue", options.hub.client_queue_capacity,
                 "events queued per browser before it is resynchronised with a snapshot")
      ->capture_default_str();
  app.add_option("--max-clients", options.hub.max_clients, "browsers connected at once")
      ->capture_default_str();
  CLI11_PARSE(app, argc, argv);
  return dash::Run(options);
}
