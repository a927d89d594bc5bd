#pragma once

// The dashboard server's budgets and deadlines, and its counters of what it refused
// (guarded_server.h explains each; docs/dashboard.md lists the defaults).

#include <chrono>
#include <cstddef>
#include <cstdint>

namespace sampleline::messaging::dashboard {

/// The most memory the dashboard's own buffers can hold, whatever the network sends it
/// (docs/dashboard.md and docs/reliability.md state the same), at the defaults of
/// HubOptions (hub.h) and ServerLimits:
///     8 MiB  JSON kept for snapshots (HubOptions::max_snapshot_bytes)
///    64 MiB  queued for browsers (16 streams x HubOptions::client_queue_bytes, 4 MiB)
///   160 MiB  a snapshot string per request being answered (16 stream workers + 4 file
///            workers, 8 MiB each)
///     8 MiB  request headers being read (max_connections 1024 x max_header_bytes + 1)
///     4 MiB  files being sent (4 file workers x kFileResponseBytes)
/// = 244 MiB and 1 KiB: at most 245 MiB. tests/web/memory_bound_test.cc adds these up from
/// the defaults; the attack tests (dashboard_attack_test.cc) measure the process against it.
inline constexpr std::size_t kFileResponseBytes = std::size_t{1} << 20;  // asset, gzip, zlib
inline constexpr std::size_t kWorstCaseMemoryBytes = std::size_t{245} << 20;

struct ServerLimits {
  int listen_backlog = 1024;
  std::size_t max_connections = 1024;
  std::size_t max_connections_per_client = 64;
  /// Event streams per peer address; beyond it the address's oldest stream is closed to
  /// make room (stream_slots.h: every local browser shares 127.0.0.1).
  std::size_t max_streams_per_client = 8;
  /// An event stream is not closed to make room before it has lived this long.
  std::chrono::milliseconds stream_min_life{2000};
  /// Worker threads for /events (each open stream holds one) and for everything else.
  std::size_t stream_threads = 16;
  std::size_t file_threads = 4;
  /// Requests for files or status that may wait for a file worker (each holds only its
  /// connection, counted under max_connections). 128: a burst of 68 requests for the 200 kB
  /// chart.umd.js (4 workers + the old 64) filled the queue at once and the page itself was
  /// told 503 (web.DashboardAttack.SixtyEightBrotliRequestsForChartJs, on a clean clone);
  /// behind 128 gzip answers of ~15 ms on 4 workers the page waits about 0.5 s.
  std::size_t file_queue = 128;
  std::size_t max_header_bytes = 8192;
  std::chrono::milliseconds request_timeout{5000};
  /// One write on an event stream; a whole response of any other request.
  std::chrono::milliseconds stream_write_timeout{5000};
  std::chrono::milliseconds response_timeout{10000};
  /// Requests served on one connection before it is closed.
  int keep_alive_requests = 100;
};

struct ServerStats {
  std::uint64_t accepted = 0;
  std::uint64_t requests = 0;            // handed to a worker
  std::uint64_t open = 0;                // connections open now
  std::uint64_t waiting = 0;             // of which waiting for a request header
  std::uint64_t refused_per_client = 0;  // over max_connections_per_client
  std::uint64_t refused_streams_per_client = 0;
  std::uint64_t evicted = 0;           // closed to make room under max_connections
  std::uint64_t refused_full = 0;      // no room and nothing to evict
  std::uint64_t request_timeouts = 0;  // no complete header within request_timeout
  std::uint64_t headers_too_large = 0;
  std::uint64_t files_busy = 0;        // 503: the file budget was full
  std::uint64_t streams_busy = 0;      // 503: every stream worker was busy
  std::uint64_t streams_evicted = 0;   // closed to make room for a newer one (stream_slots.h)
  std::uint64_t requests_refused = 0;  // 400, 404 or 405 from the gatekeeper (request_head.h)
  std::uint64_t bodies_refused = 0;    // 413: a request body was announced
  std::uint64_t ranges_dropped = 0;    // several or malformed ranges: the whole file served
};

}  // namespace sampleline::messaging::dashboard
