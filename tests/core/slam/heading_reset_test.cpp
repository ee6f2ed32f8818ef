// The heading widened to take compass fixes it refuses (RelocalisationConfig::heading_reset_*): a robot whose
// heading estimate is 20 degrees off with a tight covariance (a turn on a slippery floor the odometry
// over-counted) refuses every fix at the gate; two in a row that agree bring it back. A small disagreement, or
// the rule off, leaves the EKF's gate as it was.
#include <cmath>
#include <numbers>

#include <gtest/gtest.h>

#include "core/common/rng.hpp"
#include "core/slam/range_only_slam.hpp"

namespace smartobj::core::slam {
namespace {

struct HeadingRun {
  double final_error_rad = 0.0;
  int resets = 0;
  int accepted = 0;
  int first_accepted = 0;  // the first fix the EKF took (1-based; 0: none)
};

HeadingRun offer_fixes(double error_rad, int reset_fixes, int fixes) {
  RangeOnlySlamConfig c;
  c.bounds = EnvironmentBounds(0, 0, 10, 8);
  c.relocalisation.heading_reset_fixes = reset_fixes;
  const double truth = 0.4;
  c.initial_pose = {5.0, 4.0, truth + error_rad};
  c.initial_pose_cov = Eigen::Vector3d(1e-4, 1e-4, 1e-5).asDiagonal();
  RangeOnlySlam slam(c, common::Rng::stream(1, "slam"));
  common::Rng noise(2);
  HeadingRun out;
  for (int k = 1; k <= fixes; ++k) {
    const common::Time t = common::Time::from_seconds(k);
    const bool accepted = slam.observe_heading({t, truth + noise.normal(0.0, 0.009), 0.009});
    if (accepted && out.first_accepted == 0) out.first_accepted = k;
    out.accepted += accepted ? 1 : 0;
  }
  out.final_error_rad = std::abs(common::wrap_angle(slam.pose().theta - truth));
  out.resets = slam.heading_resets();
  return out;
}

TEST(HeadingReset, FixesRefusedInARowThatAgreeBringTheHeadingBack) {
  const double off = 20.0 * std::numbers::pi / 180.0;
  const int fixes = RelocalisationConfig{}.heading_reset_fixes;
  const HeadingRun reset = offer_fixes(off, fixes, 10);
  EXPECT_EQ(reset.resets, 1);
  EXPECT_LT(reset.final_error_rad, 0.02);
  EXPECT_EQ(reset.first_accepted, fixes);  // the last of the refused run, widened
  EXPECT_EQ(reset.accepted, 10 - fixes + 1);
  const HeadingRun off_rule = offer_fixes(off, 0, 10);
  EXPECT_EQ(off_rule.resets, 0);
  EXPECT_EQ(off_rule.accepted, 0);
  EXPECT_NEAR(off_rule.final_error_rad, off, 0.01);
}

TEST(HeadingReset, ADisagreementUnderHeadingResetMinIsLeftToTheGate) {
  const double off = 5.0 * std::numbers::pi / 180.0;  // refused by the gate, under heading_reset_min (8.6 deg)
  const HeadingRun r = offer_fixes(off, RelocalisationConfig{}.heading_reset_fixes, 10);
  EXPECT_EQ(r.resets, 0);
  EXPECT_EQ(r.accepted, 0);
}

}  // namespace
}  // namespace smartobj::core::slam
