#include "messaging/dashboard/stream_slots.h"

#include <algorithm>

namespace sampleline::messaging::dashboard {

StreamSlots::StreamSlots(std::size_t capacity, std::size_t per_client, Clock::duration min_life)
    : capacity_(std::max<std::size_t>(capacity, 1)),
      per_client_(std::max<std::size_t>(per_client, 1)),
      min_life_(min_life) {}

std::size_t StreamSlots::OpenFor(const std::string& client) const {
  const auto it = by_client_.find(client);
  return it == by_client_.end() ? 0 : it->second.size();
}

std::optional<std::uint64_t> StreamSlots::OldestEvictable(const std::string& client,
                                                          Clock::time_point now) const {
  const auto it = by_client_.find(client);
  if (it == by_client_.end() || it->second.empty()) return std::nullopt;
  const Held& oldest = it->second.front();
  if (now - oldest.since < min_life_) return std::nullopt;
  return oldest.id;
}

const std::string* StreamSlots::LargestHolder() const {
  const std::string* largest = nullptr;
  std::size_t most = 0;
  for (const auto& [client, held] : by_client_) {
    if (held.size() > most) {
      most = held.size();
      largest = &client;
    }
  }
  return largest;
}

StreamSlots::Admission StreamSlots::Admit(std::uint64_t id, const std::string& client,
                                          Clock::time_point now) {
  Admission result;
  const std::size_t holds = OpenFor(client);
  if (holds >= per_client_) {
    result.evicted = OldestEvictable(client, now);
    result.client_full = !result.evicted;
  } else if (by_id_.size() >= capacity_) {
    const std::string* largest = LargestHolder();
    if (largest != nullptr && OpenFor(*largest) >= holds + 2) {
      result.evicted = OldestEvictable(*largest, now);
    }
  } else {
    result.admitted = true;
  }
  if (result.evicted) {
    Release(*result.evicted);
    result.admitted = true;
  }
  if (result.admitted) {
    by_client_[client].push_back(Held{id, now});
    by_id_[id] = client;
  }
  return result;
}

void StreamSlots::Release(std::uint64_t id) {
  const auto it = by_id_.find(id);
  if (it == by_id_.end()) return;
  auto client = by_client_.find(it->second);
  if (client != by_client_.end()) {
    std::deque<Held>& held = client->second;
    held.erase(std::remove_if(held.begin(), held.end(), [id](const Held& h) { return h.id == id; }),
               held.end());
    if (held.empty()) by_client_.erase(client);
  }
  by_id_.erase(it);
}

}  // namespace sampleline::messaging::dashboard
