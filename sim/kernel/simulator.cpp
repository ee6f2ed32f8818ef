#include "sim/kernel/simulator.hpp"

#include <stdexcept>
#include <string>
#include <utility>

namespace smartobj::sim::kernel {

namespace {
// step() prefetches the slot of the event this many places after the one it dispatches: that slot was last
// touched when its event was scheduled, usually long ago, so with many pending events it is a miss to memory,
// longer than one callback's run. Hold model (bench/kernel/README.md), 10^6 pending: 0 -> 199 ns an event,
// 2 -> 170, 4 -> 167, 8 -> ~200 (more of each sorted batch's first events go unprefetched).
constexpr std::size_t kPrefetchAhead = 4;
}  // namespace

std::uint32_t Simulator::allocate_slot() {
  if (!free_slots_.empty()) {
    const std::uint32_t slot = free_slots_.back();
    free_slots_.pop_back();
    return slot;
  }
  states_.emplace_back();
  callbacks_.emplace_back();
  return static_cast<std::uint32_t>(states_.size() - 1);
}

EventId Simulator::schedule_at(Time when, Callback fn) {
  if (when < now_)
    throw std::invalid_argument("Simulator::schedule_at: time " + std::to_string(when.count_ns()) +
                                " ns is before now (" + std::to_string(now_.count_ns()) + " ns)");
  const std::uint32_t slot = allocate_slot();
  callbacks_[slot] = std::move(fn);
  SlotState& s = states_[slot];
  s.armed = true;
  ++live_events_;
  queue_.push({when.count_ns(), next_sequence_++, slot});
  return {slot, s.generation};
}

bool Simulator::cancel(EventId id) {
  if (!is_pending(id)) return false;
  states_[id.slot].armed = false;
  callbacks_[id.slot] = nullptr;  // release captures now; the queue entry is dropped when it surfaces
  --live_events_;
  return true;
}

bool Simulator::is_pending(EventId id) const {
  return !id.is_null() && id.slot < states_.size() && states_[id.slot].generation == id.generation &&
         states_[id.slot].armed;
}

bool Simulator::step(Time end) {
  QueueEntry e;
  while (queue_.pop_at_most(end.count_ns(), e)) {
    if (const QueueEntry* next = queue_.upcoming(kPrefetchAhead)) {
      __builtin_prefetch(&states_[next->slot]);
      __builtin_prefetch(&callbacks_[next->slot]);
    }
    SlotState& s = states_[e.slot];
    const bool live = s.armed;
    s.armed = false;
    // Retire the slot before running: the callback may schedule (reusing it) or cancel its own stale id.
    if (++s.generation == 0) s.generation = 1;
    free_slots_.push_back(e.slot);
    if (!live) continue;
    Callback fn = std::move(callbacks_[e.slot]);
    callbacks_[e.slot] = nullptr;
    --live_events_;
    now_ = Time::ns(e.time_ns);
    ++dispatched_;
    fn();
    return true;
  }
  return false;
}

void Simulator::run_until(Time end) {
  stop_requested_ = false;
  while (!stop_requested_ && step(end)) {
  }
  if (!stop_requested_ && end > now_) now_ = end;
}

bool Simulator::run_until(Time end, const std::function<bool()>& done) {
  stop_requested_ = false;
  if (done()) return true;
  while (!stop_requested_ && step(end)) {
    if (done()) return true;
  }
  if (!stop_requested_ && end > now_) now_ = end;
  return done();
}

void Simulator::run() {
  stop_requested_ = false;
  while (!stop_requested_ && step(Time::max())) {
  }
}

PeriodicId Simulator::schedule_periodic(Time first, Time period, Callback fn) {
  if (period <= Time::zero()) throw std::invalid_argument("Simulator::schedule_periodic: period must be positive");
  if (first < now_) throw std::invalid_argument("Simulator::schedule_periodic: first time is before now");
  std::uint32_t index;
  if (!free_periodics_.empty()) {
    index = free_periodics_.back();
    free_periodics_.pop_back();
  } else {
    index = static_cast<std::uint32_t>(periodics_.size());
    periodics_.emplace_back();
  }
  Periodic& p = periodics_[index];
  p.fn = std::move(fn);
  p.first = first;
  p.period = period;
  p.fired = 0;
  p.active = true;
  arm_periodic(index);
  return {index, p.generation};
}

void Simulator::arm_periodic(std::uint32_t index) {
  Periodic& p = periodics_[index];
  const Time when = p.first + p.period * static_cast<std::int64_t>(p.fired);
  p.next = schedule_at(when, [this, index] {
    Periodic& task = periodics_[index];
    ++task.fired;
    // Arm the next occurrence first, so the task may cancel itself from inside its own callback.
    arm_periodic(index);
    // Copy: the callback may cancel the task, which clears task.fn under our feet.
    Callback fn = task.fn;
    fn();
  });
}

bool Simulator::cancel_periodic(PeriodicId id) {
  if (id.is_null() || id.index >= periodics_.size()) return false;
  Periodic& p = periodics_[id.index];
  if (p.generation != id.generation || !p.active) return false;
  cancel(p.next);
  p.active = false;
  p.fn = nullptr;
  if (++p.generation == 0) p.generation = 1;
  free_periodics_.push_back(id.index);
  return true;
}

}  // namespace smartobj::sim::kernel
