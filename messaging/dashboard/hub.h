#pragma once

// The dashboard's hub: what the twin published, kept for late joiners, and fanned out to
// every connected browser through a bounded queue of its own.
//
// One thread (the LCM thread) calls Publish(); one thread per browser (the HTTP server's)
// calls NextChunk() and writes what it returns to its socket. Publish() never waits for a
// browser: it only appends to the browsers' queues under a short lock. A browser that
// cannot keep up is handled in two steps, so that it costs neither the twin nor the other
// browsers anything:
//  - samples that supersede each other (station states and pile profiles per channel, the
//    twin status) are coalesced: a queued sample is replaced by the newer one;
//  - when its queue of discrete events (cuts, increments, cycles, alarms) is full, the
//    queue is dropped and the browser is sent a fresh snapshot instead (a "resync"). The
//    snapshot holds everything the page shows, so the page loses no cut, increment, cycle
//    or alarm (within the retention limits), only the per-message updates in between.
// Both are counted per browser (dropped, coalesced, resyncs).
//
// A new run (the twin restarted, or a log is replayed again) is recognised by its sequence
// numbers starting again: the kept state is cleared and every browser gets a snapshot of
// the new run (also for the very first message, run 1). Numbers are followed per sender:
// another sender's start a run only from 0 (Publish).

#include <chrono>
#include <condition_variable>
#include <cstddef>
#include <cstdint>
#include <deque>
#include <functional>
#include <map>
#include <memory>
#include <mutex>
#include <optional>
#include <string>
#include <vector>

#include "messaging/dashboard/channel_table.h"
#include "messaging/decoder.h"

namespace sampleline::messaging::dashboard {

struct HubOptions {
  /// Discrete events queued for one browser before it is resynchronised with a snapshot.
  std::size_t client_queue_capacity = 512;
  /// Browsers connected at once; more get HTTP 503 (each holds a server thread).
  std::size_t max_clients = 16;
  /// Kept for snapshots (late joiners, resyncs); the oldest go first.
  std::size_t max_increments = 5000;
  std::size_t max_cycles = 2000;
  std::size_t max_timeline = 600;  // primary cuts, vezin phases and vezin cuts
  std::size_t max_alarms = 200;
  /// The twin's channel prefix: the line's own station-state and pile-profile channels
  /// under it (Channels::PlantSampleChannels, 6) are always kept (channel_table.h).
  std::string channel_prefix = std::string(kDefaultChannelPrefix);
  /// Other station-state and pile-profile channels kept at once; a new one beyond them
  /// displaces the one updated least recently (evicted_channels).
  std::size_t max_channels = 64;
  /// A message whose JSON is larger is refused and counted (refused_too_large); a pile
  /// profile of 40 cells x 127 classes is ~120 kB.
  std::size_t max_message_bytes = 256 * 1024;
  /// The JSON kept for snapshots; beyond it the oldest kept events go (snapshot_evicted).
  std::size_t max_snapshot_bytes = 8 * 1024 * 1024;
  /// Bytes queued for one browser before it is resynchronised, like client_queue_capacity.
  std::size_t client_queue_bytes = 4 * 1024 * 1024;
  /// Station-state history per station for the page's speed chart, thinned to one sample
  /// per this many simulated seconds.
  std::size_t station_history = 300;
  double station_history_spacing_s = 0.2;
  /// A browser that received nothing for this long gets a heartbeat (age of the last
  /// message, counters): the page's "no data for N s" and the server's way to notice a
  /// closed connection both rely on it.
  std::chrono::milliseconds heartbeat_period{1000};
  /// Steady clock; tests inject their own.
  std::function<std::chrono::steady_clock::time_point()> clock;
};

/// What the LCM side reports about its input, shown on the page.
struct SourceInfo {
  std::string url;
  std::string prefix;
  std::uint64_t received = 0;  // messages on our channels
  std::uint64_t decoded = 0;
  std::uint64_t rejected = 0;     // foreign or undecodable (decoder.h)
  std::uint64_t seq_missing = 0;  // sequence gaps: messages lost on the way
  bool ended = false;             // a file:// log reached its end
};

struct ClientStats {
  int id = 0;
  std::uint64_t chunks = 0;     // NextChunk() results with content
  std::uint64_t events = 0;     // events delivered individually
  std::uint64_t dropped = 0;    // events not delivered individually (replaced by a snapshot)
  std::uint64_t coalesced = 0;  // samples replaced by a newer one before delivery
  std::uint64_t snapshots = 0;  // snapshots sent (the first one included)
  std::uint64_t resyncs = 0;    // snapshots sent because the queue overflowed
};

struct HubStats {
  std::int64_t run = 0;            // 0 before any message; +1 per run detected
  std::uint64_t messages = 0;      // published into the hub since start (all runs)
  std::uint64_t run_messages = 0;  // of the current run
  std::size_t clients = 0;         // connected now
  std::uint64_t clients_total = 0;
  std::uint64_t clients_refused = 0;
  /// Totals over all browsers, connected or gone.
  std::uint64_t dropped = 0;
  std::uint64_t coalesced = 0;
  std::uint64_t resyncs = 0;
  std::vector<ClientStats> per_client;  // connected browsers
  SourceInfo source;
  std::size_t channels = 0;             // station and pile channels kept
  std::uint64_t evicted_channels = 0;   // other channels displaced beyond max_channels
  std::uint64_t refused_too_large = 0;  // messages over max_message_bytes
  std::uint64_t snapshot_evicted = 0;   // kept events dropped for max_snapshot_bytes
  std::size_t snapshot_bytes = 0;       // kept JSON now
};

class Hub {
 public:
  using Clock = std::chrono::steady_clock;
  class Client;

  explicit Hub(HubOptions options = {});
  ~Hub();
  Hub(const Hub&) = delete;
  Hub& operator=(const Hub&) = delete;

  /// A decoded message from the twin (LCM thread). Never blocks on a browser.
  void Publish(const DecodedMessage& message);
  /// Updates what the page shows about the input (LCM thread).
  void SetSource(const SourceInfo& source);

  /// A new browser; null if max_clients are connected (counted). Its first chunk is a
  /// snapshot of the current run.
  std::shared_ptr<Client> Connect();
  /// The browser is gone (its connection closed). Idempotent.
  void Disconnect(const std::shared_ptr<Client>& client);

  /// The next text to write to the browser's event stream (server-sent events, one
  /// "data: {json}\n\n" per event): a snapshot, queued events, or a heartbeat when nothing
  /// came for heartbeat_period. Waits at most `max_wait`; returns "" on timeout with
  /// nothing due, and std::nullopt once the hub shuts down or the client is disconnected.
  std::optional<std::string> NextChunk(Client& client, std::chrono::milliseconds max_wait);

  /// Everything the page needs to draw the current run, as one JSON object
  /// {"type":"snapshot","run",...,"events":[...]} (events in sequence order).
  std::string SnapshotJson();
  /// Counters, as JSON for /stats.json.
  std::string StatsJson();
  HubStats Stats();

  /// Wakes every NextChunk() for good (server shutdown).
  void Shutdown();

 private:
  // One kept or queued event: its sequence number and its JSON text.
  struct Item {
    std::int64_t seq = 0;
    std::shared_ptr<const std::string> json;
  };

  Clock::time_point Now() const;
  void StartNewRunLocked();
  void RetainLocked(const DecodedMessage& message, const Item& item);
  void KeepLocked(Item* slot, const Item& item);
  void PushLocked(std::deque<Item>* queue, const Item& item, std::size_t capacity);
  void TrimToBudgetLocked();
  /// Drops what is kept and queued for a channel the table displaced.
  void ForgetChannelLocked(const std::string& channel);
  std::vector<std::shared_ptr<const std::string>> SnapshotItemsLocked() const;
  std::string SnapshotHeadLocked() const;
  static std::string JoinSnapshot(const std::string& head,
                                  const std::vector<std::shared_ptr<const std::string>>& items);
  std::string HeartbeatJsonLocked(const Client& client) const;
  std::string SourceJsonLocked() const;
  std::optional<double> LastMessageAgeLocked() const;

  HubOptions options_;
  std::mutex mutex_;
  std::condition_variable wake_;
  bool shutdown_ = false;

  // The current run.
  std::int64_t run_ = 0;
  std::uint64_t run_sender_ = 0;  // DecodedMessage::sender of the run's publisher
  std::optional<std::int64_t> last_seq_;
  std::uint64_t messages_ = 0;
  std::uint64_t run_messages_ = 0;
  std::optional<Clock::time_point> last_message_time_;
  std::optional<Item> status_;
  std::map<std::string, Item> stations_;  // by channel
  std::map<std::string, std::deque<Item>> station_history_;
  std::map<std::string, double> station_history_last_s_;
  std::map<std::string, Item> piles_;  // by channel
  ChannelTable channel_table_;         // which of stations_ and piles_ are kept
  std::deque<Item> timeline_, increments_, cycles_, alarms_;
  std::size_t retained_bytes_ = 0;
  std::uint64_t refused_too_large_ = 0, snapshot_evicted_ = 0;

  SourceInfo source_;
  std::vector<std::shared_ptr<Client>> clients_;
  int next_client_id_ = 1;
  std::uint64_t clients_total_ = 0, clients_refused_ = 0;
  std::uint64_t gone_dropped_ = 0, gone_coalesced_ = 0, gone_resyncs_ = 0;
};

/// One browser's queue (opaque outside the hub but for its counters).
class Hub::Client {
 public:
  int id() const { return stats_.id; }

 private:
  friend class Hub;
  ClientStats stats_;
  bool connected_ = true;
  bool needs_snapshot_ = true;
  bool snapshot_is_resync_ = false;
  std::deque<Item> events_;
  std::size_t queued_bytes_ = 0;  // JSON in events_ and latest_
  // Coalesced samples by key, in order of first arrival.
  std::vector<std::pair<std::string, Item>> latest_;
  Clock::time_point last_sent_;
  Clock::time_point last_heartbeat_;  // or snapshot: both carry the counters
};

}  // namespace sampleline::messaging::dashboard
