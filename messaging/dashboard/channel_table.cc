#include "messaging/dashboard/channel_table.h"

#include <algorithm>

namespace sampleline::messaging::dashboard {

ChannelTable::ChannelTable(const std::vector<std::string>& reserved, std::size_t max_other)
    : reserved_(reserved.begin(), reserved.end()),
      max_other_(std::max<std::size_t>(max_other, 1)) {}

std::optional<std::string> ChannelTable::Touch(const std::string& channel) {
  if (IsReserved(channel)) {
    reserved_kept_.insert(channel);
    return std::nullopt;
  }
  if (auto it = other_index_.find(channel); it != other_index_.end()) {
    others_.splice(others_.begin(), others_, it->second);  // now the most recent
    return std::nullopt;
  }
  std::optional<std::string> evicted;
  if (others_.size() >= max_other_) {
    evicted = std::move(others_.back());
    other_index_.erase(*evicted);
    others_.pop_back();
    ++evicted_;
  }
  others_.push_front(channel);
  other_index_.emplace(channel, others_.begin());
  return evicted;
}

void ChannelTable::Clear() {
  reserved_kept_.clear();
  others_.clear();
  other_index_.clear();
}

}  // namespace sampleline::messaging::dashboard
