#pragma once
// The discrete-event kernel: one queue per simulation, ordered by (time, insertion sequence) so equal
// times run first-in first-out and a run is a pure function of its inputs (ns-3's scheme).
#include <cstdint>
#include <functional>
#include <vector>

#include "sim/kernel/event_id.hpp"
#include "sim/kernel/ladder_queue.hpp"
#include "sim/kernel/time.hpp"

namespace smartobj::sim::kernel {

class CostMeter;

class Simulator {
 public:
  using Callback = std::function<void()>;

  Time now() const { return now_; }

  // Scheduling before now() is a programming error and throws std::invalid_argument.
  EventId schedule_at(Time when, Callback fn);
  EventId schedule_in(Time delay, Callback fn) { return schedule_at(now_ + delay, std::move(fn)); }
  // O(1): marks the event; the queue drops it when it reaches the top. False if it already ran or was cancelled.
  bool cancel(EventId id);
  bool is_pending(EventId id) const;

  // Runs fn at first, first + period, first + 2 period, ... (exact multiples, no drift) until cancelled.
  PeriodicId schedule_periodic(Time first, Time period, Callback fn);
  bool cancel_periodic(PeriodicId id);

  // Runs every event with time <= end in order, then leaves now() == end (unless stop() was called).
  void run_until(Time end);
  // As run_until(end), but also stops after the first event after which `done()` holds. Returns done().
  bool run_until(Time end, const std::function<bool()>& done);
  // Runs until the queue is empty or stop() is called.
  void run();
  // Called from inside an event: the current run_* call returns after this event.
  void stop() { stop_requested_ = true; }

  // The run's cost breakdown, reached through the kernel by the models that schedule on it; null: not measured.
  void set_cost_meter(CostMeter* meter) { cost_meter_ = meter; }
  CostMeter* cost_meter() const { return cost_meter_; }

  std::size_t pending_count() const { return live_events_; }
  std::uint64_t dispatched_count() const { return dispatched_; }

 private:
  // A slot's bookkeeping, apart from its callback: cancel and is_pending touch only this compact array.
  struct SlotState {
    std::uint32_t generation = 1;
    bool armed = false;
  };
  struct Periodic {
    Callback fn;
    Time first;
    Time period;
    std::uint64_t fired = 0;
    EventId next;
    std::uint32_t generation = 1;
    bool active = false;
  };

  std::uint32_t allocate_slot();
  // Pops and runs the next live event if its time is <= end; false when there is none.
  bool step(Time end);
  void arm_periodic(std::uint32_t index);

  LadderQueue queue_;
  // Indexed by slot; split so that the per-dispatch check reads 8 bytes, not a 40-byte record.
  std::vector<SlotState> states_;
  std::vector<Callback> callbacks_;
  std::vector<std::uint32_t> free_slots_;
  std::vector<Periodic> periodics_;
  std::vector<std::uint32_t> free_periodics_;
  Time now_ = Time::zero();
  std::uint64_t next_sequence_ = 0;
  std::uint64_t dispatched_ = 0;
  std::size_t live_events_ = 0;
  bool stop_requested_ = false;
  CostMeter* cost_meter_ = nullptr;
};

}  // namespace smartobj::sim::kernel
