#include "sim/kernel/cost_meter.hpp"

#include <chrono>
#include <stdexcept>
#include <thread>

#include <gtest/gtest.h>

namespace smartobj::sim::kernel {
namespace {

using namespace std::chrono_literals;

void busy_for(std::chrono::microseconds d) {
  const auto until = std::chrono::steady_clock::now() + d;
  while (std::chrono::steady_clock::now() < until) {
  }
}

double sum_of_walls(const CostMeter& m) {
  double sum = 0.0;
  for (std::size_t i = 0; i < kCostCount; ++i) sum += m.wall_s(static_cast<Cost>(i));
  return sum;
}

TEST(CostMeter, NestedComponentsAreExclusiveAndAddUpToTheTotal) {
  CostMeter m;
  m.start();
  busy_for(2ms);
  {
    const CostMeter::Scope logic(&m, Cost::kMissionLogic);
    busy_for(2ms);
    {
      const CostMeter::Scope slam(&m, Cost::kSlam);
      busy_for(6ms);
    }
    busy_for(2ms);
  }
  m.stop();
  // The parts add up to the total, so the SLAM time is not also counted in the logic that called it (a
  // comparison of the two wall times would fail whenever the machine preempts the logic's few milliseconds).
  EXPECT_NEAR(sum_of_walls(m), m.total_wall_s(), 1e-9);
  EXPECT_GE(m.wall_s(Cost::kSlam), 0.006);
  EXPECT_GE(m.wall_s(Cost::kMissionLogic), 0.004);
  EXPECT_GE(m.wall_s(Cost::kOther), 0.002);
  EXPECT_EQ(m.wall_s(Cost::kRendering), 0.0);
}

TEST(CostMeter, CpuTimeFollowsTheComponentThatSpentIt) {
  CostMeter m;
  m.start();
  {
    const CostMeter::Scope busy(&m, Cost::kRendering);
    busy_for(60ms);  // several CPU windows, all of them rendering
  }
  {
    const CostMeter::Scope idle(&m, Cost::kOutput);
    std::this_thread::sleep_for(60ms);  // wall time without CPU time
  }
  m.stop();
  double cpu_sum = 0.0;
  for (std::size_t i = 0; i < kCostCount; ++i) cpu_sum += m.cpu_s(static_cast<Cost>(i));
  EXPECT_NEAR(cpu_sum, m.total_cpu_s(), 1e-9);
  EXPECT_GT(m.cpu_s(Cost::kRendering), 2.0 * m.cpu_s(Cost::kOutput));
  EXPECT_GE(m.wall_s(Cost::kOutput), 0.06);
}

TEST(CostMeter, ScopesOutsideARunCountNothing) {
  CostMeter m;
  { const CostMeter::Scope s(&m, Cost::kPhysics); }
  EXPECT_FALSE(m.running());
  const CostMeter::Scope none(nullptr, Cost::kPhysics);  // a null meter is allowed
  m.start();
  m.stop();
  EXPECT_EQ(m.wall_s(Cost::kPhysics), 0.0);
}

TEST(CostMeter, StoppingInsideAComponentIsAnError) {
  CostMeter m;
  m.start();
  m.enter(Cost::kRadio);
  EXPECT_THROW(m.stop(), std::logic_error);
  m.leave();
  EXPECT_THROW(m.leave(), std::logic_error);
}

TEST(CostMeter, EveryComponentHasAName) {
  for (std::size_t i = 0; i < kCostCount; ++i) EXPECT_NE(to_string(static_cast<Cost>(i)), "?");
}

}  // namespace
}  // namespace smartobj::sim::kernel
