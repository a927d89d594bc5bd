#pragma once

// Who holds the dashboard's event streams, and whom a new one displaces (issue 33 finding
// 3). Every browser on the machine connects from 127.0.0.1, so a cap per address that
// refuses the newest stream let any local process holding `per_client` streams lock every
// browser out. Instead a new stream is admitted by closing an old one:
//  - its address already holds `per_client`: that address's oldest stream goes;
//  - every slot is taken (`capacity`): the oldest stream of the address holding the most
//    goes, if that address holds at least two more than the newcomer's (so that the slots
//    end up shared evenly; a flood of one stream per address still gets 503, as before);
//  - a stream younger than `min_life` is never closed this way: a process that reopens
//    each stream it loses cannot make the streams churn faster than that, and a browser
//    that has just connected keeps its stream at least that long.
// Nothing else decides: the newest stream is refused only when no stream may be closed.
// The caller locks; the class only keeps the books.

#include <chrono>
#include <cstddef>
#include <cstdint>
#include <deque>
#include <optional>
#include <string>
#include <unordered_map>

namespace sampleline::messaging::dashboard {

class StreamSlots {
 public:
  using Clock = std::chrono::steady_clock;

  StreamSlots(std::size_t capacity, std::size_t per_client, Clock::duration min_life);

  struct Admission {
    bool admitted = false;
    /// Admitted in place of this stream (already released here): the caller closes it.
    std::optional<std::uint64_t> evicted;
    /// Refused because the address holds `per_client` streams that are all too young.
    bool client_full = false;
  };
  /// A new stream `id` from `client` at `now`.
  Admission Admit(std::uint64_t id, const std::string& client, Clock::time_point now);
  /// The stream ended (no-op for one that was evicted or never admitted).
  void Release(std::uint64_t id);

  std::size_t open() const { return by_id_.size(); }
  std::size_t OpenFor(const std::string& client) const;

 private:
  struct Held {
    std::uint64_t id = 0;
    Clock::time_point since;
  };
  // The oldest of `client`'s streams, if it has lived min_life by `now`.
  std::optional<std::uint64_t> OldestEvictable(const std::string& client,
                                               Clock::time_point now) const;
  const std::string* LargestHolder() const;

  std::size_t capacity_, per_client_;
  Clock::duration min_life_;
  std::unordered_map<std::string, std::deque<Held>> by_client_;  // oldest first
  std::unordered_map<std::uint64_t, std::string> by_id_;
};

}  // namespace sampleline::messaging::dashboard
