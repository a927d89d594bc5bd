#include "messaging/dashboard/hub.h"

#include <algorithm>
#include <nlohmann/json.hpp>
#include <utility>

#include "messaging/dashboard/event_json.h"

namespace sampleline::messaging::dashboard {
namespace {

using nlohmann::json;

// Text fields come from the network: invalid UTF-8 must not make the dump throw.
std::string Dump(const json& j) { return j.dump(-1, ' ', false, json::error_handler_t::replace); }

void AppendEvent(std::string* out, const std::string& json_text) {
  out->append("data: ");
  out->append(json_text);
  out->append("\n\n");
}

}  // namespace

Hub::Hub(HubOptions options)
    : options_(std::move(options)),
      channel_table_(Channels(options_.channel_prefix).PlantSampleChannels(),
                     options_.max_channels) {
  if (options_.client_queue_capacity < 1) options_.client_queue_capacity = 1;
}

Hub::~Hub() { Shutdown(); }

Hub::Clock::time_point Hub::Now() const { return options_.clock ? options_.clock() : Clock::now(); }

void Hub::Publish(const DecodedMessage& message) {
  // Serialise once, outside the lock, for every browser and for the snapshot.
  Item item{message.seq, std::make_shared<const std::string>(Dump(ToJson(message)))};
  if (item.json->size() > options_.max_message_bytes) {
    std::lock_guard<std::mutex> lock(mutex_);
    ++refused_too_large_;
    return;
  }
  const bool coalescable = message.kind == MessageKind::kStationState ||
                           message.kind == MessageKind::kPileProfile ||
                           message.kind == MessageKind::kTwinStatus;
  const std::string key =
      message.kind == MessageKind::kTwinStatus ? std::string() : message.channel;
  {
    std::lock_guard<std::mutex> lock(mutex_);
    // Every run numbers its messages from 0: a number that goes back is a new run. The
    // first message of all starts run 1 the same way, so that every page learns the run
    // from a snapshot. Per sender (issue 33): only the run's own sender's numbers count,
    // and another sender starts a run only with a first message (seq 0, as a restarted
    // twin or lcm-logplayer does), so that a forged number cannot end the run.
    const bool run_sender = message.sender == run_sender_;
    if (run_ == 0 || (run_sender && last_seq_ && message.seq < *last_seq_) ||
        (!run_sender && message.seq == 0)) {
      StartNewRunLocked();
      run_sender_ = message.sender;
    }
    // Anyone on the network can invent channels under our prefix: they displace each
    // other, never the line's own (channel_table.h).
    if (coalescable && !key.empty()) {
      if (std::optional<std::string> evicted = channel_table_.Touch(key)) {
        ForgetChannelLocked(*evicted);
      }
    }
    if (message.sender == run_sender_) last_seq_ = message.seq;
    ++messages_;
    ++run_messages_;
    last_message_time_ = Now();
    RetainLocked(message, item);

    for (const std::shared_ptr<Client>& client : clients_) {
      if (client->needs_snapshot_) continue;  // the snapshot will include this message
      if (coalescable) {
        auto it = std::find_if(client->latest_.begin(), client->latest_.end(),
                               [&key](const auto& entry) { return entry.first == key; });
        if (it != client->latest_.end()) {
          client->queued_bytes_ -= it->second.json->size();
          it->second = item;
          ++client->stats_.coalesced;
        } else {
          client->latest_.emplace_back(key, item);
        }
        client->queued_bytes_ += item.json->size();
        continue;
      }
      if (client->events_.size() >= options_.client_queue_capacity ||
          client->queued_bytes_ + item.json->size() > options_.client_queue_bytes) {
        // Too slow for the event rate: stop queueing, send it the whole picture instead.
        client->stats_.dropped += client->events_.size() + client->latest_.size() + 1;
        client->events_.clear();
        client->latest_.clear();
        client->queued_bytes_ = 0;
        client->needs_snapshot_ = true;
        client->snapshot_is_resync_ = true;
        continue;
      }
      client->events_.push_back(item);
      client->queued_bytes_ += item.json->size();
    }
  }
  wake_.notify_all();
}

void Hub::SetSource(const SourceInfo& source) {
  std::lock_guard<std::mutex> lock(mutex_);
  source_ = source;
}

void Hub::StartNewRunLocked() {
  ++run_;
  last_seq_.reset();
  run_messages_ = 0;
  status_.reset();
  stations_.clear();
  station_history_.clear();
  station_history_last_s_.clear();
  piles_.clear();
  channel_table_.Clear();
  timeline_.clear();
  increments_.clear();
  cycles_.clear();
  alarms_.clear();
  retained_bytes_ = 0;
  for (const std::shared_ptr<Client>& client : clients_) {
    // What is queued belongs to the old run: the page starts over from a snapshot.
    client->events_.clear();
    client->latest_.clear();
    client->queued_bytes_ = 0;
    client->needs_snapshot_ = true;
    client->snapshot_is_resync_ = false;
  }
}

void Hub::KeepLocked(Item* slot, const Item& item) {
  if (slot->json) retained_bytes_ -= slot->json->size();
  *slot = item;
  retained_bytes_ += item.json->size();
}

void Hub::PushLocked(std::deque<Item>* queue, const Item& item, std::size_t capacity) {
  queue->push_back(item);
  retained_bytes_ += item.json->size();
  while (queue->size() > capacity) {
    retained_bytes_ -= queue->front().json->size();
    queue->pop_front();
  }
}

void Hub::TrimToBudgetLocked() {
  // Over the snapshot budget: the oldest kept event goes first, whatever its kind, so that
  // the snapshot stays the most recent stretch of the run.
  while (retained_bytes_ > options_.max_snapshot_bytes) {
    std::deque<Item>* oldest = nullptr;
    auto consider = [&oldest](std::deque<Item>* queue) {
      if (!queue->empty() && (!oldest || queue->front().seq < oldest->front().seq)) oldest = queue;
    };
    for (std::deque<Item>* queue : {&timeline_, &increments_, &cycles_, &alarms_}) consider(queue);
    for (auto& [channel, history] : station_history_) consider(&history);
    if (!oldest) return;  // only the latest samples are left: they are capped by channels
    retained_bytes_ -= oldest->front().json->size();
    oldest->pop_front();
    ++snapshot_evicted_;
  }
}

void Hub::ForgetChannelLocked(const std::string& channel) {
  auto forget = [this](std::map<std::string, Item>* kept, const std::string& key) {
    if (auto it = kept->find(key); it != kept->end()) {
      retained_bytes_ -= it->second.json->size();
      kept->erase(it);
    }
  };
  forget(&stations_, channel);
  forget(&piles_, channel);
  if (auto it = station_history_.find(channel); it != station_history_.end()) {
    for (const Item& item : it->second) retained_bytes_ -= item.json->size();
    station_history_.erase(it);
  }
  station_history_last_s_.erase(channel);
  // A browser's coalesced samples are keyed by channel too: they must not grow with the
  // channels an attacker invents.
  for (const std::shared_ptr<Client>& client : clients_) {
    auto& latest = client->latest_;
    auto it = std::find_if(latest.begin(), latest.end(),
                           [&channel](const auto& entry) { return entry.first == channel; });
    if (it == latest.end()) continue;
    client->queued_bytes_ -= it->second.json->size();
    latest.erase(it);
  }
}

void Hub::RetainLocked(const DecodedMessage& message, const Item& item) {
  switch (message.kind) {
    case MessageKind::kTwinStatus:
      if (!status_) status_ = Item{};
      KeepLocked(&*status_, item);
      break;
    case MessageKind::kStationState: {
      KeepLocked(&stations_[message.channel], item);
      const double t_s = static_cast<double>(message.utime) * 1e-6;
      auto last = station_history_last_s_.find(message.channel);
      if (last == station_history_last_s_.end() || t_s < last->second ||
          t_s - last->second >= options_.station_history_spacing_s) {
        PushLocked(&station_history_[message.channel], item, options_.station_history);
        station_history_last_s_[message.channel] = t_s;
      }
      break;
    }
    case MessageKind::kPileProfile:
      KeepLocked(&piles_[message.channel], item);
      break;
    case MessageKind::kPrimaryCut:
    case MessageKind::kVezinPhase:
    case MessageKind::kVezinCut:
      PushLocked(&timeline_, item, options_.max_timeline);
      break;
    case MessageKind::kIncrementResult:
      PushLocked(&increments_, item, options_.max_increments);
      break;
    case MessageKind::kCycleSummary:
      PushLocked(&cycles_, item, options_.max_cycles);
      break;
    case MessageKind::kAlarm:
      PushLocked(&alarms_, item, options_.max_alarms);
      break;
  }
  TrimToBudgetLocked();
}

std::shared_ptr<Hub::Client> Hub::Connect() {
  std::lock_guard<std::mutex> lock(mutex_);
  if (shutdown_ || clients_.size() >= options_.max_clients) {
    ++clients_refused_;
    return nullptr;
  }
  auto client = std::make_shared<Client>();
  client->stats_.id = next_client_id_++;
  client->last_sent_ = Now();
  client->last_heartbeat_ = client->last_sent_;
  clients_.push_back(client);
  ++clients_total_;
  return client;
}

void Hub::Disconnect(const std::shared_ptr<Client>& client) {
  if (!client) return;
  {
    std::lock_guard<std::mutex> lock(mutex_);
    auto it = std::find(clients_.begin(), clients_.end(), client);
    if (it == clients_.end()) return;
    gone_dropped_ += client->stats_.dropped;
    gone_coalesced_ += client->stats_.coalesced;
    gone_resyncs_ += client->stats_.resyncs;
    client->connected_ = false;
    clients_.erase(it);
  }
  wake_.notify_all();
}

std::optional<std::string> Hub::NextChunk(Client& client, std::chrono::milliseconds max_wait) {
  std::unique_lock<std::mutex> lock(mutex_);
  const Clock::time_point deadline = Now() + max_wait;
  while (true) {
    if (shutdown_ || !client.connected_) return std::nullopt;
    const bool pending =
        client.needs_snapshot_ || !client.events_.empty() || !client.latest_.empty();
    const Clock::time_point now = Now();
    if (pending) break;
    const Clock::time_point heartbeat_due = client.last_sent_ + options_.heartbeat_period;
    if (now >= heartbeat_due) {
      client.last_sent_ = now;
      client.last_heartbeat_ = now;
      ++client.stats_.chunks;
      std::string out;
      AppendEvent(&out, HeartbeatJsonLocked(client));
      return out;
    }
    if (now >= deadline) return std::string();
    wake_.wait_for(lock, std::min(heartbeat_due, deadline) - now);
  }

  // Take what is due under the lock; join the text outside it, so that a browser with a
  // long queue (megabytes) never holds up Publish().
  std::vector<std::shared_ptr<const std::string>> parts;
  std::string snapshot_head;
  if (client.needs_snapshot_) {
    snapshot_head = SnapshotHeadLocked();
    parts = SnapshotItemsLocked();
    client.needs_snapshot_ = false;
    ++client.stats_.snapshots;
    if (client.snapshot_is_resync_) ++client.stats_.resyncs;
    client.snapshot_is_resync_ = false;
  } else {
    parts.reserve(client.events_.size() + client.latest_.size() + 1);
    for (const Item& item : client.events_) parts.push_back(item.json);
    for (const auto& entry : client.latest_) parts.push_back(entry.second.json);
    client.stats_.events += parts.size();
  }
  const Clock::time_point now = Now();
  bool heartbeat_added = false;
  if (snapshot_head.empty() && now - client.last_heartbeat_ >= 2 * options_.heartbeat_period) {
    // A busy stream has no idle time for heartbeats; the page still needs the counters.
    parts.push_back(std::make_shared<const std::string>(HeartbeatJsonLocked(client)));
    heartbeat_added = true;
  }
  if (!snapshot_head.empty() || heartbeat_added) client.last_heartbeat_ = now;
  client.events_.clear();
  client.latest_.clear();
  client.queued_bytes_ = 0;
  ++client.stats_.chunks;
  client.last_sent_ = now;
  const bool is_snapshot = !snapshot_head.empty();
  lock.unlock();

  std::string out;
  if (is_snapshot) {
    AppendEvent(&out, JoinSnapshot(snapshot_head, parts));
  } else {
    std::size_t size = 0;
    for (const auto& part : parts) size += part->size() + 8;
    out.reserve(size);
    for (const auto& part : parts) AppendEvent(&out, *part);
  }
  return out;
}

std::optional<double> Hub::LastMessageAgeLocked() const {
  if (!last_message_time_) return std::nullopt;
  return std::chrono::duration<double>(Now() - *last_message_time_).count();
}

std::string Hub::SourceJsonLocked() const {
  return Dump(json{{"url", source_.url},
                   {"prefix", source_.prefix},
                   {"received", source_.received},
                   {"decoded", source_.decoded},
                   {"rejected", source_.rejected},
                   {"seq_missing", source_.seq_missing},
                   {"ended", source_.ended}});
}

std::string Hub::HeartbeatJsonLocked(const Client& client) const {
  const std::optional<double> age = LastMessageAgeLocked();
  json j = {{"type", "heartbeat"},
            {"run", run_},
            {"messages", run_messages_},
            {"last_message_age_s", age ? json(*age) : json(nullptr)},
            {"clients", clients_.size()},
            {"client",
             {{"id", client.stats_.id},
              {"dropped", client.stats_.dropped},
              {"coalesced", client.stats_.coalesced},
              {"resyncs", client.stats_.resyncs}}}};
  std::string text = Dump(j);
  text.pop_back();  // '}'
  return text + ",\"source\":" + SourceJsonLocked() + "}";
}

std::vector<std::shared_ptr<const std::string>> Hub::SnapshotItemsLocked() const {
  std::vector<const Item*> items;
  if (status_) items.push_back(&*status_);
  for (const auto& [channel, item] : stations_) items.push_back(&item);
  for (const auto& [channel, history] : station_history_) {
    for (const Item& item : history) items.push_back(&item);
  }
  for (const auto& [channel, item] : piles_) items.push_back(&item);
  for (const std::deque<Item>* queue : {&timeline_, &increments_, &cycles_, &alarms_}) {
    for (const Item& item : *queue) items.push_back(&item);
  }
  // In publishing order, so that the page applies them as it would have live; a
  // station's latest state may also be in its history: once only.
  std::sort(items.begin(), items.end(), [](const Item* a, const Item* b) {
    return a->seq != b->seq ? a->seq < b->seq : a->json.get() < b->json.get();
  });
  items.erase(std::unique(items.begin(), items.end(),
                          [](const Item* a, const Item* b) { return a->json == b->json; }),
              items.end());
  std::vector<std::shared_ptr<const std::string>> out;
  out.reserve(items.size());
  for (const Item* item : items) out.push_back(item->json);
  return out;
}

std::string Hub::SnapshotHeadLocked() const {
  const std::optional<double> age = LastMessageAgeLocked();
  json header = {{"type", "snapshot"},
                 {"run", run_},
                 {"messages", run_messages_},
                 {"last_message_age_s", age ? json(*age) : json(nullptr)}};
  std::string text = Dump(header);
  text.pop_back();  // '}'
  return text + ",\"source\":" + SourceJsonLocked();
}

std::string Hub::JoinSnapshot(const std::string& head,
                              const std::vector<std::shared_ptr<const std::string>>& items) {
  std::size_t size = head.size() + 16;
  for (const auto& item : items) size += item->size() + 1;
  std::string text;
  text.reserve(size);
  text += head;
  text += ",\"events\":[";
  for (std::size_t i = 0; i < items.size(); ++i) {
    if (i > 0) text += ',';
    text += *items[i];
  }
  text += "]}";
  return text;
}

std::string Hub::SnapshotJson() {
  std::unique_lock<std::mutex> lock(mutex_);
  const std::string head = SnapshotHeadLocked();
  const std::vector<std::shared_ptr<const std::string>> items = SnapshotItemsLocked();
  lock.unlock();
  return JoinSnapshot(head, items);
}

HubStats Hub::Stats() {
  std::lock_guard<std::mutex> lock(mutex_);
  HubStats stats;
  stats.run = run_;
  stats.messages = messages_;
  stats.run_messages = run_messages_;
  stats.clients = clients_.size();
  stats.clients_total = clients_total_;
  stats.clients_refused = clients_refused_;
  stats.dropped = gone_dropped_;
  stats.coalesced = gone_coalesced_;
  stats.resyncs = gone_resyncs_;
  for (const std::shared_ptr<Client>& client : clients_) {
    stats.per_client.push_back(client->stats_);
    stats.dropped += client->stats_.dropped;
    stats.coalesced += client->stats_.coalesced;
    stats.resyncs += client->stats_.resyncs;
  }
  stats.source = source_;
  stats.evicted_channels = channel_table_.evicted();
  stats.refused_too_large = refused_too_large_;
  stats.snapshot_evicted = snapshot_evicted_;
  stats.snapshot_bytes = retained_bytes_;
  stats.channels = stations_.size() + piles_.size();
  return stats;
}

std::string Hub::StatsJson() {
  const HubStats stats = Stats();
  json clients = json::array();
  for (const ClientStats& c : stats.per_client) {
    clients.push_back({{"id", c.id},
                       {"chunks", c.chunks},
                       {"events", c.events},
                       {"dropped", c.dropped},
                       {"coalesced", c.coalesced},
                       {"snapshots", c.snapshots},
                       {"resyncs", c.resyncs}});
  }
  const SourceInfo& s = stats.source;
  return Dump(json{{"run", stats.run},
                   {"messages", stats.messages},
                   {"run_messages", stats.run_messages},
                   {"clients", stats.clients},
                   {"clients_total", stats.clients_total},
                   {"clients_refused", stats.clients_refused},
                   {"dropped", stats.dropped},
                   {"coalesced", stats.coalesced},
                   {"resyncs", stats.resyncs},
                   {"per_client", clients},
                   {"channels", stats.channels},
                   {"evicted_channels", stats.evicted_channels},
                   {"refused_too_large", stats.refused_too_large},
                   {"snapshot_bytes", stats.snapshot_bytes},
                   {"snapshot_evicted", stats.snapshot_evicted},
                   {"source",
                    {{"url", s.url},
                     {"prefix", s.prefix},
                     {"received", s.received},
                     {"decoded", s.decoded},
                     {"rejected", s.rejected},
                     {"seq_missing", s.seq_missing},
                     {"ended", s.ended}}}});
}

void Hub::Shutdown() {
  {
    std::lock_guard<std::mutex> lock(mutex_);
    shutdown_ = true;
  }
  wake_.notify_all();
}

}  // namespace sampleline::messaging::dashboard
