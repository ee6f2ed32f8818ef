#include "sim/kernel/simulator.hpp"

#include <stdexcept>
#include <string>
#include <utility>

namespace smartobj::sim::kernel {

namespace {
constexpr std::size_t kArity = 4;
}

void Simulator::heap_push(Entry e) {
  std::size_t i = heap_.size();
  heap_.push_back(e);
  while (i > 0) {
    const std::size_t parent = (i - 1) / kArity;
    if (!before(e, heap_[parent])) break;
    heap_[i] = heap_[parent];
    i = parent;
  }
  heap_[i] = e;
}

Simulator::Entry Simulator::heap_pop() {
  const Entry top = heap_.front();
  const Entry last = heap_.back();
  heap_.pop_back();
  const std::size_t n = heap_.size();
  if (n == 0) return top;
  std::size_t i = 0;
  for (;;) {
    const std::size_t first_child = i * kArity + 1;
    if (first_child >= n) break;
    std::size_t best = first_child;
    const std::size_t end = first_child + kArity < n ? first_child + kArity : n;
    for (std::size_t c = first_child + 1; c < end; ++c)
      if (before(heap_[c], heap_[best])) best = c;
    if (!before(heap_[best], last)) break;
    heap_[i] = heap_[best];
    i = best;
  }
  heap_[i] = last;
  return top;
}

EventId Simulator::schedule_at(Time when, Callback fn) {
  if (when < now_)
    throw std::invalid_argument("Simulator::schedule_at: time " + std::to_string(when.count_ns()) +
                                " ns is before now (" + std::to_string(now_.count_ns()) + " ns)");
  std::uint32_t slot;
  if (!free_slots_.empty()) {
    slot = free_slots_.back();
    free_slots_.pop_back();
  } else {
    slot = static_cast<std::uint32_t>(slots_.size());
    slots_.emplace_back();
  }
  Slot& s = slots_[slot];
  s.fn = std::move(fn);
  s.armed = true;
  ++live_events_;
  heap_push({when.count_ns(), next_sequence_++, slot});
  return {slot, s.generation};
}

bool Simulator::cancel(EventId id) {
  if (!is_pending(id)) return false;
  Slot& s = slots_[id.slot];
  s.armed = false;
  s.fn = nullptr;
  --live_events_;
  return true;
}

bool Simulator::is_pending(EventId id) const {
  return !id.is_null() && id.slot < slots_.size() && slots_[id.slot].generation == id.generation &&
         slots_[id.slot].armed;
}

bool Simulator::step(Time end) {
  while (!heap_.empty()) {
    if (heap_.front().time_ns > end.count_ns()) return false;
    const Entry e = heap_pop();
    Slot& s = slots_[e.slot];
    const bool live = s.armed;
    Callback fn = std::move(s.fn);
    s.fn = nullptr;
    s.armed = false;
    // Retire the slot before running: the callback may schedule (reusing it) or cancel its own stale id.
    if (++s.generation == 0) s.generation = 1;
    free_slots_.push_back(e.slot);
    if (!live) continue;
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
