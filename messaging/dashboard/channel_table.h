#pragma once

// Which station-state and pile-profile channels the hub keeps (issue 33). Anyone on the
// group can invent channels under our prefix; with a plain cap, 64 invented ones locked
// the real run's channels out for the whole run. So:
//  - the line's own channels (Channels::PlantSampleChannels) are reserved: always kept,
//    never counted against the cap, never evicted;
//  - any other channel is kept too, up to a cap; a new one beyond it evicts the other
//    channel updated least recently (counted), so invented channels only ever displace
//    each other and a plant that publishes a channel we do not know still gets in.

#include <cstddef>
#include <cstdint>
#include <list>
#include <optional>
#include <set>
#include <string>
#include <unordered_map>
#include <vector>

namespace sampleline::messaging::dashboard {

class ChannelTable {
 public:
  /// `max_other` >= 1: channels outside `reserved` kept at once.
  ChannelTable(const std::vector<std::string>& reserved, std::size_t max_other);

  /// `channel` was updated: keeps it. Returns the channel it displaced, if any (the
  /// caller forgets what it held for it).
  std::optional<std::string> Touch(const std::string& channel);
  /// Forgets every channel (a new run); the reservations stay.
  void Clear();

  bool IsReserved(const std::string& channel) const { return reserved_.contains(channel); }
  /// Channels kept now (reserved ones only once they were updated).
  std::size_t size() const { return reserved_kept_.size() + others_.size(); }
  /// Channels displaced so far (all runs).
  std::uint64_t evicted() const { return evicted_; }

 private:
  std::set<std::string> reserved_;
  std::size_t max_other_;
  std::set<std::string> reserved_kept_;
  std::list<std::string> others_;  // most recently updated first
  std::unordered_map<std::string, std::list<std::string>::iterator> other_index_;
  std::uint64_t evicted_ = 0;
};

}  // namespace sampleline::messaging::dashboard
