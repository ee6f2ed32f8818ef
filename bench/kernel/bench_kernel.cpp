// Event-kernel throughput in the "hold" model: the queue holds N pending events at random future
// times; each step dispatches the earliest one, whose callback schedules one replacement, so the
// queue size stays N. items_per_second = events scheduled and dispatched per second.
#include <benchmark/benchmark.h>

#include <cstdint>
#include <vector>

#include "core/common/rng.hpp"
#include "sim/kernel/simulator.hpp"

namespace {

using smartobj::core::common::Rng;
using smartobj::sim::kernel::EventId;
using smartobj::sim::kernel::Simulator;
using smartobj::sim::kernel::Time;

// Pending events are spread over this horizon; replacements land uniformly in (now, now + horizon).
constexpr std::int64_t kHorizonNs = 1'000'000'000;

// What a callback needs, behind one pointer so the std::function stays in its small buffer: this
// measures the kernel, not the allocator (a capture of more than 16 bytes would allocate per event).
struct HoldModel {
  Simulator sim;
  Rng rng = Rng::stream(1, "bench_kernel");
  std::vector<EventId> victims;  // ring of events to cancel later (cancellation variant)
  std::size_t victim_next = 0;
  bool cancelling = false;
  std::uint64_t cancelled = 0;

  Time random_delay() { return Time::ns(1 + static_cast<std::int64_t>(rng.uniform_int(kHorizonNs))); }
  void schedule_one() {
    sim.schedule_in(random_delay(), [this] { on_event(); });
  }
  void on_event() {
    schedule_one();
    if (cancelling) {
      // One extra event that will never run: scheduled beyond the horizon, cancelled a ring's length later.
      EventId& slot = victims[victim_next];
      if (sim.cancel(slot)) ++cancelled;
      slot = sim.schedule_in(Time::ns(2 * kHorizonNs) + random_delay(), [] {});
      victim_next = (victim_next + 1) % victims.size();
    }
    sim.stop();  // exactly one dispatch per benchmark iteration
  }
};

void prefill(HoldModel& m, std::int64_t pending) {
  for (std::int64_t i = 0; i < pending; ++i) m.schedule_one();
}

void BM_ScheduleDispatch(benchmark::State& state) {
  HoldModel m;
  prefill(m, state.range(0));
  for (auto _ : state) m.sim.run();
  state.SetItemsProcessed(state.iterations());
  state.counters["pending"] = static_cast<double>(m.sim.pending_count());
}
BENCHMARK(BM_ScheduleDispatch)->Arg(1'000)->Arg(1'000'000);

void BM_ScheduleDispatchCancel(benchmark::State& state) {
  HoldModel m;
  m.cancelling = true;
  m.victims.resize(1'000);
  prefill(m, state.range(0));
  for (auto _ : state) m.sim.run();
  // One item = one dispatched event plus one scheduled-then-cancelled event.
  state.SetItemsProcessed(state.iterations());
  state.counters["cancelled"] = static_cast<double>(m.cancelled);
  state.counters["pending"] = static_cast<double>(m.sim.pending_count());
}
BENCHMARK(BM_ScheduleDispatchCancel)->Arg(1'000)->Arg(1'000'000);

// Filling the queue alone (schedule cost with a growing heap), for reference.
void BM_ScheduleOnly(benchmark::State& state) {
  for (auto _ : state) {
    HoldModel m;
    prefill(m, state.range(0));
    benchmark::DoNotOptimize(m.sim.pending_count());
  }
  state.SetItemsProcessed(state.iterations() * state.range(0));
}
BENCHMARK(BM_ScheduleOnly)->Arg(1'000'000)->Unit(benchmark::kMillisecond);

}  // namespace

BENCHMARK_MAIN();
