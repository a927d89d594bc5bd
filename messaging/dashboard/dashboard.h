#pragma once

// The live dashboard (issue #7): subscribes to a twin's LCM channels and serves a page
// that follows the run over server-sent events. `sampleline dashboard` calls Run().
//
//   GET /              the page (index.html, dashboard.js, dashboard.css, chart.umd.js:
//                      embedded in the binary at build time, so it works offline)
//   GET /events        text/event-stream: a snapshot, then one JSON event per message
//   GET /snapshot.json the current run as the page would draw it
//   GET /stats.json    hub and per-browser counters (messages, drops, resyncs)

#include <atomic>
#include <memory>
#include <string>
#include <thread>

#include "messaging/channels.h"
#include "messaging/dashboard/hub.h"
#include "messaging/dashboard/listen_socket.h"
#include "messaging/dashboard/server_limits.h"

namespace sampleline::messaging {
class LcmBus;
class Subscriber;
}  // namespace sampleline::messaging

namespace sampleline::messaging::dashboard {

class GuardedServer;

struct DashboardOptions {
  /// LCM provider URL; "" takes LCM's default (LCM_DEFAULT_URL, else udpm). A file:// log
  /// URL (file://PATH?speed=K) shows a recorded run directly.
  std::string lcm_url;
  /// The page listens on this address only; 127.0.0.1 keeps it on the machine.
  std::string bind_address = "127.0.0.1";
  /// TCP port; 0 takes any free port (see Dashboard::port()).
  int port = 8080;
  std::string channel_prefix = std::string(kDefaultChannelPrefix);
  /// "" serves the embedded page; a directory serves its files first (page development),
  /// falling back to the embedded ones.
  std::string asset_dir;
  /// LCM queues this many messages for the dashboard's subscription before it drops
  /// (LCM's default of 30 loses bursts).
  int lcm_queue_capacity = 10000;
  HubOptions hub;
  /// Connection budgets and deadlines (guarded_server.h); stream_threads follows
  /// hub.max_clients.
  ServerLimits server;
};

/// Server and subscriber, on threads of their own.
class Dashboard {
 public:
  /// Opens the LCM URL. @throws std::invalid_argument on a bad URL, prefix, port or asset
  /// directory.
  explicit Dashboard(DashboardOptions options);
  ~Dashboard();
  Dashboard(const Dashboard&) = delete;
  Dashboard& operator=(const Dashboard&) = delete;

  /// Binds the port and starts serving and subscribing.
  /// @throws ListenError if the address cannot be bound (port taken, not local).
  void Start();
  /// Stops both threads and closes every browser's stream. Idempotent.
  void Stop();

  /// The bound port (after Start()).
  int port() const { return port_; }
  /// "http://ADDRESS:PORT/".
  std::string url() const;
  Hub& hub() { return hub_; }
  /// The listening address is a loopback one.
  bool loopback_only() const;
  ServerStats server_stats() const;

 private:
  void SetUpRoutes();
  void LcmLoop();

  DashboardOptions options_;
  Hub hub_;
  std::unique_ptr<GuardedServer> server_;
  std::unique_ptr<LcmBus> bus_;
  std::unique_ptr<Subscriber> subscriber_;
  std::thread lcm_thread_;
  std::atomic<bool> stop_{false};
  bool started_ = false;
  int port_ = 0;
};

/// `sampleline dashboard`: serves until SIGINT or SIGTERM. Prints the page's URL on
/// stdout ("dashboard: serving http://127.0.0.1:8080/ ...") and errors on stderr.
/// Warns on stderr when the address is not a loopback one. Returns the process exit code
/// (0 after a signal, 2 on bad options or an address or port that cannot be bound, e.g.
/// "port 8080 is in use on 127.0.0.1 ...").
int Run(const DashboardOptions& options);

}  // namespace sampleline::messaging::dashboard
