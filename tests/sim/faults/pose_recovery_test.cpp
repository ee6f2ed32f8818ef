// The recovery measure of a fault that moves the robot behind its software's back: the error at the start, its
// peak, and when it came back under max(1 m, start + 0.5 m) for good.
#include "sim/faults/pose_recovery.hpp"

#include <gtest/gtest.h>

namespace smartobj::sim::faults {
namespace {

using core::common::Time;

TEST(PoseRecovery, TimeToComeBackIsFromTheFaultsStartToTheLastReturnUnderTheThreshold) {
  PoseRecovery r(Time::s(10));
  r.observe(Time::s(9), 5.0);  // before the fault: ignored
  r.observe(Time::s(10), 0.2);
  EXPECT_DOUBLE_EQ(r.threshold_m(), 1.0);
  EXPECT_EQ(r.recovered_after_s(), 0.0);  // not thrown off (yet)
  r.observe(Time::s(11), 4.0);
  EXPECT_TRUE(r.thrown_off());
  EXPECT_FALSE(r.recovered_after_s());
  r.observe(Time::s(14), 0.9);
  EXPECT_DOUBLE_EQ(*r.recovered_after_s(), 4.0);
  r.observe(Time::s(15), 1.5);  // off again: the return that counts is the last
  EXPECT_FALSE(r.recovered_after_s());
  r.observe(Time::s(20), 0.5);
  EXPECT_DOUBLE_EQ(*r.recovered_after_s(), 10.0);
  EXPECT_DOUBLE_EQ(r.peak_error_m(), 4.0);
  EXPECT_DOUBLE_EQ(*r.error_at_start_m(), 0.2);
}

TEST(PoseRecovery, AnEstimateAlreadyOffRaisesTheThreshold) {
  PoseRecovery r(Time::zero());
  r.observe(Time::zero(), 1.2);
  EXPECT_DOUBLE_EQ(r.threshold_m(), 1.7);
  r.observe(Time::s(1), 1.6);
  EXPECT_FALSE(r.thrown_off());
  EXPECT_FALSE(PoseRecovery(Time::zero()).recovered_after_s());  // nothing observed: nothing to say
}

}  // namespace
}  // namespace smartobj::sim::faults
