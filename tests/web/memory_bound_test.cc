// The dashboard's documented worst-case memory (server_limits.h, docs/dashboard.md) is the
// sum of its budgets at their defaults: this adds them up, so that a budget raised without
// the documented figure fails here.

#include <gtest/gtest.h>

#include <algorithm>

#include "messaging/dashboard/assets.h"
#include "messaging/dashboard/hub.h"
#include "messaging/dashboard/server_limits.h"

namespace sampleline::messaging::dashboard {
namespace {

TEST(MemoryBound, TheBudgetsAddUpToTheDocumentedWorstCase) {
  const HubOptions hub;
  const ServerLimits server;
  const std::size_t kept = hub.max_snapshot_bytes;
  const std::size_t queued = hub.max_clients * hub.client_queue_bytes;
  // A stream worker (one per browser, Dashboard sets stream_threads = max_clients) or a
  // file worker answering /snapshot.json holds one snapshot string while it sends it.
  const std::size_t snapshots = (hub.max_clients + server.file_threads) * hub.max_snapshot_bytes;
  const std::size_t headers = server.max_connections * (server.max_header_bytes + 1);
  const std::size_t files = server.file_threads * kFileResponseBytes;
  const std::size_t sum = kept + queued + snapshots + headers + files;
  EXPECT_LE(sum, kWorstCaseMemoryBytes);
  // Stated to the MiB: the figure is the sum, not a loose ceiling over it.
  EXPECT_GT(sum + (std::size_t{1} << 20), kWorstCaseMemoryBytes);
}

TEST(MemoryBound, AFileResponseFitsItsShare) {
  // httplib copies the asset into the response, gzip makes a second, smaller copy, and
  // zlib's deflate state is ~256 KiB (windowBits 15, memLevel 8: zlib's zconf.h).
  std::size_t largest = 0;
  for (const Asset& asset : EmbeddedAssets()) largest = std::max(largest, asset.body.size());
  EXPECT_LE(2 * largest + 256 * 1024, kFileResponseBytes) << "largest asset " << largest;
}

}  // namespace
}  // namespace sampleline::messaging::dashboard
