#include "messaging/dashboard/dashboard.h"

#include <httplib.h>
#include <sys/resource.h>

#include <algorithm>
#include <chrono>
#include <csignal>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <nlohmann/json.hpp>
#include <sstream>
#include <stdexcept>
#include <string_view>
#include <utility>

#include "messaging/dashboard/assets.h"
#include "messaging/dashboard/guarded_server.h"
#include "messaging/decoder.h"
#include "messaging/lcm_bus.h"

namespace sampleline::messaging::dashboard {
namespace {

// A file name the page may ask for: no directories, nothing hidden.
bool IsPlainFileName(std::string_view name) {
  if (name.empty() || name.front() == '.') return false;
  for (char c : name) {
    const bool ok = (c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z') || (c >= '0' && c <= '9') ||
                    c == '.' || c == '_' || c == '-';
    if (!ok) return false;
  }
  return true;
}

std::optional<std::string> ReadFile(const std::filesystem::path& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) return std::nullopt;
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

// The dashboard only reads a log: LCM's file provider would truncate it with mode=w.
void CheckReadOnlyLogUrl(const std::string& url) {
  const std::size_t query = url.find('?');
  if (query == std::string::npos) return;
  std::string_view rest = std::string_view(url).substr(query + 1);
  while (!rest.empty()) {
    const std::string_view pair = rest.substr(0, rest.find('&'));
    if (pair.starts_with("mode=") && pair != "mode=r") {
      throw std::invalid_argument("a log is only read here: \"" + std::string(pair) +
                                  "\" in --lcm-url " + url +
                                  " is not allowed (use mode=r or "
                                  "leave it out)");
    }
    rest = pair.size() < rest.size() ? rest.substr(pair.size() + 1) : std::string_view();
  }
}

std::string ServerStatsJson(const ServerStats& s) {
  return nlohmann::json{{"accepted", s.accepted},
                        {"requests", s.requests},
                        {"open", s.open},
                        {"waiting", s.waiting},
                        {"refused_per_client", s.refused_per_client},
                        {"refused_streams_per_client", s.refused_streams_per_client},
                        {"evicted", s.evicted},
                        {"refused_full", s.refused_full},
                        {"request_timeouts", s.request_timeouts},
                        {"headers_too_large", s.headers_too_large},
                        {"files_busy", s.files_busy},
                        {"streams_busy", s.streams_busy},
                        {"streams_evicted", s.streams_evicted},
                        {"requests_refused", s.requests_refused},
                        {"bodies_refused", s.bodies_refused},
                        {"ranges_dropped", s.ranges_dropped}}
      .dump();
}

// The hub keeps room for the twin's own channels under the prefix (channel_table.h).
HubOptions HubOptionsFor(const DashboardOptions& options) {
  HubOptions hub = options.hub;
  hub.channel_prefix = options.channel_prefix;
  return hub;
}

}  // namespace

std::string_view ContentTypeFor(std::string_view name) {
  auto ends_with = [name](std::string_view ext) { return name.ends_with(ext); };
  if (ends_with(".html")) return "text/html; charset=utf-8";
  if (ends_with(".js")) return "text/javascript; charset=utf-8";
  if (ends_with(".css")) return "text/css; charset=utf-8";
  if (ends_with(".json")) return "application/json";
  if (ends_with(".png")) return "image/png";
  if (ends_with(".svg")) return "image/svg+xml";
  return "application/octet-stream";
}

Dashboard::Dashboard(DashboardOptions options)
    : options_(std::move(options)), hub_(HubOptionsFor(options_)) {
  if (options_.port < 0 || options_.port > 65535) {
    throw std::invalid_argument("dashboard port must be 0..65535, got " +
                                std::to_string(options_.port));
  }
  if (!options_.asset_dir.empty() && !std::filesystem::is_directory(options_.asset_dir)) {
    throw std::invalid_argument("dashboard asset directory \"" + options_.asset_dir +
                                "\" is not a directory");
  }
  if (options_.lcm_url.starts_with("file://")) CheckReadOnlyLogUrl(options_.lcm_url);
  // Validates the prefix (std::invalid_argument) before anything is opened.
  const Channels channels(options_.channel_prefix);
  bus_ = std::make_unique<LcmBus>(options_.lcm_url);
  bus_->set_queue_capacity(options_.lcm_queue_capacity);
  subscriber_ = std::make_unique<Subscriber>(
      bus_.get(), options_.channel_prefix,
      [this](const DecodedMessage& message) { hub_.Publish(message); });
  SourceInfo source;
  source.url = options_.lcm_url.empty() ? "(LCM default)" : options_.lcm_url;
  source.prefix = options_.channel_prefix;
  hub_.SetSource(source);

  // Our own connection handling around httplib's request parsing (guarded_server.h): a
  // stream worker per browser (the hub admits max_clients), a few for the files.
  options_.server.stream_threads = options_.hub.max_clients;
  server_ = std::make_unique<GuardedServer>(options_.server);
  SetUpRoutes();
}

Dashboard::~Dashboard() { Stop(); }

std::string Dashboard::url() const {
  return "http://" + options_.bind_address + ":" + std::to_string(port_) + "/";
}

void Dashboard::SetUpRoutes() {
  server_->Get("/events", [this](const httplib::Request&, httplib::Response& res) {
    std::shared_ptr<Hub::Client> client = hub_.Connect();
    if (!client) {
      res.status = 503;
      res.set_content("too many dashboard clients\n", "text/plain");
      return;
    }
    res.set_header("Cache-Control", "no-store");
    res.set_header("X-Accel-Buffering", "no");
    res.set_chunked_content_provider(
        "text/event-stream",
        [this, client, first = true](std::size_t /*offset*/, httplib::DataSink& sink) mutable {
          if (first) {
            first = false;
            // The browser's EventSource retries after 1 s when the stream breaks.
            static constexpr std::string_view kRetry = "retry: 1000\n\n";
            if (!sink.write(kRetry.data(), kRetry.size())) return false;
          }
          // A stream evicted for a newer one (stream_slots.h) ends here, not a write later.
          if (!sink.is_writable()) return false;
          const std::optional<std::string> chunk =
              hub_.NextChunk(*client, std::chrono::milliseconds(500));
          if (!chunk) return false;  // shutting down: close the stream
          // An empty write would end the chunked body: write only what there is.
          if (!chunk->empty() && !sink.write(chunk->data(), chunk->size())) return false;
          return true;
        },
        [this, client](bool /*success*/) { hub_.Disconnect(client); });
  });
  server_->Get("/snapshot.json", [this](const httplib::Request&, httplib::Response& res) {
    res.set_header("Cache-Control", "no-store");
    res.set_content(hub_.SnapshotJson(), "application/json");
  });
  server_->Get("/stats.json", [this](const httplib::Request&, httplib::Response& res) {
    res.set_header("Cache-Control", "no-store");
    // The hub's counters and the server's refusals (guarded_server.h) in one object.
    std::string text = hub_.StatsJson();
    text.pop_back();  // '}'
    text += ",\"server\":" + ServerStatsJson(server_->Stats()) + "}";
    res.set_content(text, "application/json");
  });
  server_->Get(R"(/([^/]*))", [this](const httplib::Request& req, httplib::Response& res) {
    std::string name = req.matches[1];
    if (name.empty()) name = "index.html";
    if (!IsPlainFileName(name)) {
      res.status = 404;
      return;
    }
    if (!options_.asset_dir.empty()) {
      if (std::optional<std::string> body =
              ReadFile(std::filesystem::path(options_.asset_dir) / name)) {
        res.set_header("Cache-Control", "no-cache");
        res.set_content(*body, std::string(ContentTypeFor(name)));
        return;
      }
    }
    for (const Asset& asset : EmbeddedAssets()) {
      if (asset.name == name) {
        res.set_header("Cache-Control", "no-cache");
        res.set_content(asset.body.data(), asset.body.size(), std::string(ContentTypeFor(name)));
        return;
      }
    }
    res.status = 404;
  });
}

void Dashboard::Start() {
  if (started_) return;
  server_->Listen(options_.bind_address, options_.port);  // ListenError: exit 2
  port_ = server_->port();
  started_ = true;
  server_->Start();
  lcm_thread_ = std::thread([this] { LcmLoop(); });
}

bool Dashboard::loopback_only() const { return server_->loopback(); }

ServerStats Dashboard::server_stats() const { return server_->Stats(); }

void Dashboard::LcmLoop() {
  const bool is_log = options_.lcm_url.starts_with("file://");
  SourceInfo source;
  source.url = options_.lcm_url.empty() ? "(LCM default)" : options_.lcm_url;
  source.prefix = options_.channel_prefix;
  auto report = [&] {
    const DecoderCounters& c = subscriber_->counters();
    source.received = c.received;
    source.decoded = c.decoded;
    source.rejected = c.rejected();
    source.seq_missing = c.seq_missing;
    hub_.SetSource(source);
  };
  auto last_report = std::chrono::steady_clock::now();
  while (!stop_.load()) {
    int status = 0;
    try {
      status = bus_->Handle(100);
    } catch (const std::exception& e) {
      // Only the hub's own failure could get here (the decoder never throws on input):
      // report it and keep serving what the page has.
      std::cerr << "dashboard: message handling failed: " << e.what() << "\n";
    }
    if (status < 0) {
      if (is_log) {
        source.ended = true;
        report();
        break;  // the recorded run is complete: keep serving it
      }
      std::this_thread::sleep_for(std::chrono::milliseconds(100));  // transport hiccup
    }
    // Counters for the page: after every batch, but at most 10 times a second.
    const auto now = std::chrono::steady_clock::now();
    if (now - last_report > std::chrono::milliseconds(100)) {
      report();
      last_report = now;
    }
  }
  report();
}

void Dashboard::Stop() {
  if (!started_) return;
  started_ = false;
  stop_.store(true);
  hub_.Shutdown();  // ends every event stream, or the server would wait for them
  server_->Shutdown();
  if (lcm_thread_.joinable()) lcm_thread_.join();
}

namespace {

std::atomic<int> g_signal{0};
extern "C" void OnStopSignal(int signal) { g_signal.store(signal); }

}  // namespace

int Run(const DashboardOptions& options) {
  // Room for ServerLimits::max_connections sockets (a soft limit of 1024 is common);
  // beyond the descriptors the server evicts idle connections, it does not fail.
  rlimit files{};
  if (::getrlimit(RLIMIT_NOFILE, &files) == 0) {
    const rlim_t wanted = static_cast<rlim_t>(options.server.max_connections + 256);
    if (files.rlim_cur < wanted) {
      files.rlim_cur = std::min(wanted, files.rlim_max);
      ::setrlimit(RLIMIT_NOFILE, &files);
    }
  }
  std::unique_ptr<Dashboard> dashboard;
  try {
    dashboard = std::make_unique<Dashboard>(options);
  } catch (const std::invalid_argument& e) {
    std::cerr << "dashboard: " << e.what() << "\n";
    return 2;
  }
  try {
    dashboard->Start();
  } catch (const ListenError& e) {
    std::cerr << "dashboard: " << e.what() << "\n";
    return 2;
  }
  if (!dashboard->loopback_only()) {
    std::cerr << "dashboard: warning: listening on " << options.bind_address
              << ", beyond this machine: anyone who can reach port " << dashboard->port()
              << " can watch the run (no authentication, no TLS). Keep --bind 127.0.0.1 and "
                 "use an SSH tunnel unless the network is trusted.\n";
  }
  std::cout << "dashboard: serving " << dashboard->url() << " (LCM "
            << (options.lcm_url.empty() ? "default URL" : options.lcm_url) << ", channels "
            << options.channel_prefix << "*)" << std::endl;

  g_signal.store(0);
  struct sigaction action {};
  action.sa_handler = OnStopSignal;
  sigemptyset(&action.sa_mask);
  struct sigaction old_int {
  }, old_term{};
  sigaction(SIGINT, &action, &old_int);
  sigaction(SIGTERM, &action, &old_term);
  while (g_signal.load() == 0) std::this_thread::sleep_for(std::chrono::milliseconds(100));
  sigaction(SIGINT, &old_int, nullptr);
  sigaction(SIGTERM, &old_term, nullptr);

  dashboard->Stop();
  const HubStats stats = dashboard->hub().Stats();
  std::cout << "dashboard: stopped; " << stats.messages << " messages, " << stats.run << " run(s), "
            << stats.clients_total << " browser connection(s), " << stats.dropped
            << " events dropped for slow browsers" << std::endl;
  return 0;
}

}  // namespace sampleline::messaging::dashboard
