#include "kernel/event_queue.h"

#include <algorithm>
#include <stdexcept>
#include <utility>

namespace sampleline::kernel {

EventTypeId EventQueue::RegisterType(EventType type) {
  types_.push_back(std::move(type));
  return static_cast<EventTypeId>(types_.size() - 1);
}

bool EventQueue::Later(const HeapEntry& a, const HeapEntry& b) {
  // True when a comes after b: the earliest (time, priority, sequence) is on top.
  if (a.time != b.time) return a.time > b.time;
  if (a.priority != b.priority) return a.priority > b.priority;
  return a.sequence > b.sequence;
}

bool EventQueue::IsLive(const HeapEntry& e) const {
  const Slot& s = slots_[e.slot];
  return s.pending && s.sequence == e.sequence;
}

// The heap is 4-ary: half the depth of a binary heap, so a push or pop touches half as
// many cache lines when the queue is large (measured in tests/kernel/kernel_bench.cc).
constexpr std::size_t kArity = 4;

void EventQueue::SiftUp(std::size_t i) {
  const HeapEntry e = heap_[i];
  while (i > 0) {
    const std::size_t parent = (i - 1) / kArity;
    if (!Later(heap_[parent], e)) break;
    heap_[i] = heap_[parent];
    i = parent;
  }
  heap_[i] = e;
}

void EventQueue::SiftDown(std::size_t i) {
  const std::size_t n = heap_.size();
  const HeapEntry e = heap_[i];
  for (;;) {
    const std::size_t first = i * kArity + 1;
    if (first >= n) break;
    std::size_t best = first;
    const std::size_t last = std::min(first + kArity, n);
    for (std::size_t c = first + 1; c < last; ++c) {
      if (Later(heap_[best], heap_[c])) best = c;
    }
    if (!Later(e, heap_[best])) break;
    heap_[i] = heap_[best];
    i = best;
  }
  heap_[i] = e;
}

void EventQueue::PopTop() {
  heap_.front() = heap_.back();
  heap_.pop_back();
  if (!heap_.empty()) SiftDown(0);
}

void EventQueue::Push(std::uint32_t slot) {
  Slot& s = slots_[slot];
  s.sequence = next_sequence_++;
  heap_.push_back({s.time, types_[s.type].priority, s.sequence, slot});
  SiftUp(heap_.size() - 1);
}

EventId EventQueue::Schedule(SimTime time, EventTypeId type, EventHandler handler) {
  if (type >= types_.size()) {
    throw std::invalid_argument("EventQueue::Schedule: unregistered event type " +
                                std::to_string(type));
  }
  std::uint32_t slot = 0;
  if (!free_slots_.empty()) {
    slot = free_slots_.back();
    free_slots_.pop_back();
  } else {
    slot = static_cast<std::uint32_t>(slots_.size());
    slots_.emplace_back();
  }
  Slot& s = slots_[slot];
  s.handler = std::move(handler);
  s.type = type;
  s.time = time;
  s.pending = true;
  Push(slot);
  ++pending_;
  return {slot, s.generation};
}

bool EventQueue::IsPending(EventId id) const {
  return id.slot < slots_.size() && slots_[id.slot].pending &&
         slots_[id.slot].generation == id.generation;
}

SimTime EventQueue::TimeOf(EventId id) const {
  if (!IsPending(id)) throw std::invalid_argument("EventQueue::TimeOf: event is not pending");
  return slots_[id.slot].time;
}

bool EventQueue::Cancel(EventId id) {
  if (!IsPending(id)) return false;
  Slot& s = slots_[id.slot];
  s.pending = false;
  s.handler = nullptr;
  ++s.generation;
  free_slots_.push_back(id.slot);
  --pending_;
  // The heap entry stays until it reaches the top; it is recognised as stale there.
  return true;
}

bool EventQueue::Reschedule(EventId id, SimTime time) {
  if (!IsPending(id)) return false;
  slots_[id.slot].time = time;
  Push(id.slot);  // the old entry's sequence no longer matches: it is stale
  return true;
}

void EventQueue::DropStaleTop() {
  while (!heap_.empty() && !IsLive(heap_.front())) PopTop();
}

SimTime EventQueue::NextTime() {
  DropStaleTop();
  return heap_.empty() ? SimTime::Max() : heap_.front().time;
}

bool EventQueue::PopNext(DueEvent* out) {
  DropStaleTop();
  if (heap_.empty()) return false;
  const HeapEntry top = heap_.front();
  PopTop();
  Slot& s = slots_[top.slot];
  out->time = top.time;
  out->type = s.type;
  out->sequence = top.sequence;
  out->handler = std::move(s.handler);
  s.handler = nullptr;
  s.pending = false;
  ++s.generation;
  free_slots_.push_back(top.slot);
  --pending_;
  return true;
}

}  // namespace sampleline::kernel
