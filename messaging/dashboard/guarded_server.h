#pragma once

// The dashboard's HTTP server: cpp-httplib parses requests and runs the routes, but the
// connections are ours, so that nothing on the network can deny the page (issue 17 item 6:
// with httplib's own loop, 100 slow-loris connections, 500 idle sockets or 500 event-stream
// clients left probes unanswered).
//
//   accept ──> gatekeeper thread (epoll) ──complete header──> stream budget (/events)
//              reads every request header           └───────> file budget (everything else)
//              against a deadline; idle keep-alive
//              connections wait here, holding no thread
//
// - A connection must deliver a whole request header within `request_timeout` of being
//   accepted (or of its previous response): a slow-loris client is closed then, and while
//   it waits it holds no worker thread, only a file descriptor.
// - The listen backlog is real (`listen_backlog`, httplib's is 5), the socket has no
//   SO_REUSEPORT (listen_socket.h).
// - Event streams and the other requests have separate worker budgets; a full budget is
//   answered at once with 503 by the gatekeeper, never queued without bound.
// - Every request header is vetted before a worker sees it (request_head.h): parsed
//   strictly, classified and routed on one decoding of its path, no body, one range at
//   most; httplib gets the vetted, normalised header block.
// - Per peer address: at most `max_connections_per_client` open connections and
//   `max_streams_per_client` event streams; a new stream beyond that (or beyond every
//   stream worker) closes an old one (stream_slots.h). Overall at most
//   `max_connections`: beyond it the connection that has waited longest for its request
//   header is closed to make room, so a flood of idle sockets cannot lock out a new client.
// Everything refused is counted (Stats(), shown in /stats.json).

#include <httplib.h>

#include <atomic>
#include <chrono>
#include <cstddef>
#include <cstdint>
#include <memory>
#include <mutex>
#include <string>
#include <thread>
#include <unordered_map>
#include <vector>

#include "messaging/dashboard/listen_socket.h"
#include "messaging/dashboard/server_limits.h"
#include "messaging/dashboard/stream_slots.h"
#include "messaging/dashboard/work_pool.h"

namespace sampleline::messaging::dashboard {

class GuardedServer : public httplib::Server {
 public:
  explicit GuardedServer(ServerLimits limits);
  ~GuardedServer() override;

  /// Opens the listening socket. @throws ListenError (listen_socket.h).
  void Listen(const std::string& address, int port);
  /// Starts accepting (after Listen()).
  void Start();
  /// Stops accepting and closes every connection; the caller must first end the event
  /// streams (Hub::Shutdown()). Idempotent.
  void Shutdown();

  int port() const { return listen_ ? listen_->port() : 0; }
  bool loopback() const { return listen_ && listen_->loopback(); }
  ServerStats Stats() const;

 private:
  using Clock = std::chrono::steady_clock;
  struct Connection {
    int fd = -1;
    std::string ip;
    int port = 0;
    std::string buffer;  // request bytes read so far
    Clock::time_point deadline;
    int requests = 0;
    bool stream = false;   // the current request is an event stream holding a slot
    std::uint64_t id = 0;  // its slot (stream_slots_)
  };
  using ConnectionPtr = std::shared_ptr<Connection>;

  // httplib's own accept loop is never started; should it call this, refuse politely.
  bool process_and_close_socket(socket_t sock) override;

  void GatekeeperLoop();
  void AcceptAll();
  void Watch(const ConnectionPtr& connection);
  void ReadSome(const ConnectionPtr& connection);
  void Dispatch(const ConnectionPtr& connection);
  bool Vet(const ConnectionPtr& connection);
  bool AdmitStream(const ConnectionPtr& connection);
  void ExpireWaiting(Clock::time_point now);
  bool EvictOldestWaiting();
  void Unwatch(const ConnectionPtr& connection);
  void Serve(const ConnectionPtr& connection);
  void GiveBack(const ConnectionPtr& connection);
  void Close(const ConnectionPtr& connection);

  ServerLimits limits_;
  std::unique_ptr<ListenSocket> listen_;
  std::unique_ptr<WorkPool> stream_pool_, file_pool_;
  std::thread gatekeeper_;
  int epoll_fd_ = -1;
  int wake_fd_ = -1;
  std::atomic<bool> stopping_{false};
  bool started_ = false;

  // Gatekeeper thread only: connections waiting for their request header.
  std::unordered_map<int, ConnectionPtr> waiting_;

  // Connections handed back by workers for their next request.
  std::mutex returned_mutex_;
  std::vector<ConnectionPtr> returned_;

  // Open connections per peer address, and the event streams (every thread).
  mutable std::mutex table_mutex_;
  std::unordered_map<std::string, std::size_t> per_client_;
  std::size_t open_ = 0;
  StreamSlots stream_slots_;
  std::unordered_map<std::uint64_t, ConnectionPtr> streams_;  // by slot id
  std::uint64_t next_stream_id_ = 0;

  struct Counters {
    std::atomic<std::uint64_t> accepted{0}, requests{0}, refused_per_client{0},
        refused_streams_per_client{0}, evicted{0}, refused_full{0}, request_timeouts{0},
        headers_too_large{0}, files_busy{0}, streams_busy{0}, waiting{0}, streams_evicted{0},
        requests_refused{0}, bodies_refused{0}, ranges_dropped{0};
  };
  Counters counters_;
};

}  // namespace sampleline::messaging::dashboard
