#pragma once

#include <cstdint>
#include <deque>
#include <functional>
#include <string>
#include <vector>

#include "kernel/sim_time.h"

namespace sampleline::kernel {

/// What a discrete event does when it is dispatched.
using EventHandler = std::function<void()>;

/// Index of a registered event type (see EventQueue::RegisterType).
using EventTypeId = std::uint32_t;

/// A typed event kind: its name (for observers, logs and messages) and its priority.
/// Among events at the same time, a lower priority value is dispatched first.
struct EventType {
  std::string name;
  int priority = 0;
};

/// Handle of a scheduled event. Stays valid (and refers to the same event) across
/// Reschedule; becomes stale when the event is dispatched or cancelled.
struct EventId {
  std::uint32_t slot = UINT32_MAX;
  std::uint32_t generation = 0;
  bool valid() const { return slot != UINT32_MAX; }
  bool operator==(const EventId&) const = default;
};

/// A pending event popped from the queue.
struct DueEvent {
  SimTime time;
  EventTypeId type = 0;
  std::uint64_t sequence = 0;  // insertion order, the last tie-breaker
  EventHandler handler;
};

/// The future event set: a 4-ary heap ordered by (time, priority, insertion sequence).
///
/// Never ordered by pointer value or by anything that changes between runs, so equal
/// inputs give equal dispatch orders. Cancel and Reschedule are O(log n) amortised: a
/// stale heap entry is dropped when it reaches the top (lazy deletion), and slots of
/// finished events are reused.
class EventQueue {
 public:
  /// Registers an event kind and returns its id (ids are dense, from 0).
  EventTypeId RegisterType(EventType type);
  const EventType& type(EventTypeId id) const { return types_.at(id); }
  std::size_t type_count() const { return types_.size(); }

  /// @pre `type` was registered. @throws std::invalid_argument on an unknown type.
  EventId Schedule(SimTime time, EventTypeId type, EventHandler handler);

  /// Removes a pending event. Returns false (and does nothing) if it is no longer pending.
  bool Cancel(EventId id);

  /// Moves a pending event to `time`. It is ordered as if inserted now (a new sequence
  /// number), keeping its type and handler. Returns false if it is no longer pending.
  bool Reschedule(EventId id, SimTime time);

  bool IsPending(EventId id) const;
  /// Time of a pending event. @throws std::invalid_argument if it is not pending.
  SimTime TimeOf(EventId id) const;

  bool empty() const { return pending_ == 0; }
  std::size_t size() const { return pending_; }

  /// Time of the next event, or SimTime::Max() when the queue is empty.
  SimTime NextTime();

  /// Removes the next event into `out`. Returns false when the queue is empty.
  bool PopNext(DueEvent* out);

 private:
  struct HeapEntry {
    SimTime time;
    int priority;
    std::uint64_t sequence;
    std::uint32_t slot;
  };
  struct Slot {
    EventHandler handler;
    EventTypeId type = 0;
    std::uint64_t sequence = 0;  // the live heap entry of this slot has this sequence
    SimTime time;
    std::uint32_t generation = 0;
    bool pending = false;
  };
  static bool Later(const HeapEntry& a, const HeapEntry& b);
  bool IsLive(const HeapEntry& e) const;
  void DropStaleTop();
  void Push(std::uint32_t slot);
  void SiftUp(std::size_t i);
  void SiftDown(std::size_t i);
  void PopTop();

  std::deque<EventType> types_;  // deque: names keep their address as types are added
  std::vector<HeapEntry> heap_;
  std::vector<Slot> slots_;
  std::vector<std::uint32_t> free_slots_;
  std::uint64_t next_sequence_ = 0;
  std::size_t pending_ = 0;
};

}  // namespace sampleline::kernel
