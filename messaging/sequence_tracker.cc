#include "messaging/sequence_tracker.h"

#include <algorithm>
#include <limits>

namespace sampleline::messaging {
namespace {

void SaturatingAdd(std::uint64_t* total, std::uint64_t n) {
  *total = n > std::numeric_limits<std::uint64_t>::max() - *total
               ? std::numeric_limits<std::uint64_t>::max()
               : *total + n;
}

}  // namespace

void SequenceTracker::Observe(std::uint64_t sender, std::int64_t seq) {
  auto it = std::find_if(senders_.begin(), senders_.end(),
                         [sender](const Sender& s) { return s.key == sender; });
  if (it == senders_.end()) {
    if (senders_.size() >= kMaxSenders) {
      senders_.pop_back();
      ++displaced_;
    }
    senders_.push_front(Sender{sender, seq, {}});
    return;  // a sender's first number says nothing about what was lost
  }
  senders_.splice(senders_.begin(), senders_, it);
  Sender& s = senders_.front();
  SequenceCounts step;
  if (seq > s.last_seq) {
    // In unsigned arithmetic: the step of INT64_MIN to INT64_MAX fits in 64 bits unsigned,
    // not signed.
    const std::uint64_t gap =
        static_cast<std::uint64_t>(seq) - static_cast<std::uint64_t>(s.last_seq) - 1;
    if (gap > kMaxGap) {
      step.jumps = 1;
    } else {
      step.missing = gap;
    }
  } else {
    step.backwards = 1;
  }
  s.last_seq = seq;
  for (SequenceCounts* counts : {&s.counts, &totals_}) {
    SaturatingAdd(&counts->missing, step.missing);
    SaturatingAdd(&counts->backwards, step.backwards);
    SaturatingAdd(&counts->jumps, step.jumps);
  }
}

const SequenceCounts* SequenceTracker::ForSender(std::uint64_t sender) const {
  auto it = std::find_if(senders_.begin(), senders_.end(),
                         [sender](const Sender& s) { return s.key == sender; });
  return it == senders_.end() ? nullptr : &it->counts;
}

}  // namespace sampleline::messaging
