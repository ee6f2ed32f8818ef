#include "sim/kernel/simulator.hpp"

#include <gtest/gtest.h>

#include <stdexcept>
#include <vector>

#include "sim/kernel/random_streams.hpp"

namespace smartobj::sim::kernel {
namespace {
using namespace time_literals;

TEST(Simulator, RunsInTimeOrderAndEqualTimesFifo) {
  Simulator sim;
  std::vector<int> order;
  sim.schedule_at(5_ms, [&] { order.push_back(3); });
  sim.schedule_at(1_ms, [&] { order.push_back(1); });
  sim.schedule_at(5_ms, [&] { order.push_back(4); });
  sim.schedule_at(2_ms, [&] { order.push_back(2); });
  sim.schedule_at(5_ms, [&] { order.push_back(5); });
  sim.run();
  EXPECT_EQ(order, (std::vector<int>{1, 2, 3, 4, 5}));
  EXPECT_EQ(sim.now(), 5_ms);
}

TEST(Simulator, ScheduleInIsRelativeToNow) {
  Simulator sim;
  Time seen;
  sim.schedule_at(10_ms, [&] { sim.schedule_in(3_ms, [&] { seen = sim.now(); }); });
  sim.run();
  EXPECT_EQ(seen, 13_ms);
}

TEST(Simulator, SchedulingIntoThePastThrows) {
  Simulator sim;
  sim.run_until(1_s);
  EXPECT_THROW(sim.schedule_at(999_ms, [] {}), std::invalid_argument);
  EXPECT_NO_THROW(sim.schedule_at(1_s, [] {}));
}

TEST(Simulator, CancelIsOneShotAndStaleIdsAreHarmless) {
  Simulator sim;
  int ran = 0;
  const EventId a = sim.schedule_at(1_ms, [&] { ++ran; });
  const EventId b = sim.schedule_at(2_ms, [&] { ran += 10; });
  EXPECT_TRUE(sim.is_pending(a));
  EXPECT_TRUE(sim.cancel(b));
  EXPECT_FALSE(sim.cancel(b));
  sim.run();
  EXPECT_EQ(ran, 1);
  EXPECT_FALSE(sim.is_pending(a));
  // a's slot gets reused by c; cancelling the stale a must not cancel c.
  int c_ran = 0;
  const EventId c = sim.schedule_in(1_ms, [&] { ++c_ran; });
  EXPECT_FALSE(sim.cancel(a));
  EXPECT_TRUE(sim.is_pending(c));
  sim.run();
  EXPECT_EQ(c_ran, 1);
  EXPECT_EQ(sim.pending_count(), 0u);
}

TEST(Simulator, PeriodicTaskFiresAtExactMultiplesUntilCancelled) {
  Simulator sim;
  std::vector<Time> times;
  PeriodicId id;
  id = sim.schedule_periodic(3_ms, 10_ms, [&] {
    times.push_back(sim.now());
    if (times.size() == 4) sim.cancel_periodic(id);
  });
  sim.run_until(1_s);
  EXPECT_EQ(times, (std::vector<Time>{3_ms, 13_ms, 23_ms, 33_ms}));
  EXPECT_FALSE(sim.cancel_periodic(id));
  EXPECT_EQ(sim.now(), 1_s);
}

TEST(Simulator, RunUntilTimeLeavesLaterEventsPending) {
  Simulator sim;
  int ran = 0;
  sim.schedule_at(1_s, [&] { ++ran; });
  sim.schedule_at(2_s, [&] { ++ran; });
  sim.run_until(1_s);
  EXPECT_EQ(ran, 1);
  EXPECT_EQ(sim.pending_count(), 1u);
}

TEST(Simulator, RunUntilConditionStopsAfterTheEventThatMadeItTrue) {
  Simulator sim;
  int count = 0;
  sim.schedule_periodic(0_ms, 1_ms, [&] { ++count; });
  const bool done = sim.run_until(10_s, [&] { return count == 7; });
  EXPECT_TRUE(done);
  EXPECT_EQ(count, 7);
  EXPECT_EQ(sim.now(), 6_ms);
}

TEST(Simulator, StopFromInsideAnEvent) {
  Simulator sim;
  int count = 0;
  sim.schedule_periodic(0_ms, 1_ms, [&] {
    if (++count == 3) sim.stop();
  });
  sim.run_until(1_s);
  EXPECT_EQ(count, 3);
  EXPECT_EQ(sim.now(), 2_ms);
}

TEST(RandomStreams, StreamsDependOnlyOnSeedAndName) {
  RandomStreams s1(5), s2(5);
  auto a = s1.stream("odometry");
  (void)s1.stream("radio").next_u64();  // drawing from another stream must not matter
  auto b = s2.stream("odometry");
  EXPECT_EQ(a.next_u64(), b.next_u64());
}

}  // namespace
}  // namespace smartobj::sim::kernel
