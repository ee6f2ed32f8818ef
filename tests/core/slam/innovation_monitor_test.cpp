#include "core/slam/innovation_monitor.hpp"

#include <gtest/gtest.h>

#include "core/common/rng.hpp"

namespace smartobj::core::slam {
namespace {

constexpr double kSigmaDb = 4.0;
constexpr double kVar = kSigmaDb * kSigmaDb;

TEST(InnovationMonitor, UnbiasedInnovationsAreNeverFlagged) {
  InnovationMonitor monitor{InnovationMonitorConfig{}};
  common::Rng rng(3);
  double worst = 0.0;
  for (int k = 0; k < 5000; ++k) {
    monitor.add(rng.normal(0.0, kSigmaDb), kVar, 1.0, kVar);
    worst = std::max(worst, monitor.statistic());
    ASSERT_FALSE(monitor.inconsistent()) << "packet " << k << ", statistic " << monitor.statistic();
  }
  EXPECT_GT(worst, 1.0);  // the statistic does move: it is not stuck at 0
}

TEST(InnovationMonitor, ASustainedBiasIsFlaggedOnceTheWindowHoldsEnough) {
  const InnovationMonitorConfig cfg;
  InnovationMonitor monitor{cfg};
  common::Rng rng(4);
  int flagged_at = -1;
  for (int k = 0; k < 100 && flagged_at < 0; ++k) {
    monitor.add(rng.normal(8.0, kSigmaDb), kVar, 1.0, kVar);  // 8 dB louder than predicted, every packet
    if (monitor.inconsistent()) flagged_at = k + 1;
  }
  EXPECT_GE(flagged_at, static_cast<int>(cfg.min_packets));  // no verdict on less than min_packets
  EXPECT_LE(flagged_at, static_cast<int>(cfg.min_packets) + 2);
}

TEST(InnovationMonitor, CorrelatedPacketsCountForWhatTheyAreWorth) {
  const InnovationMonitorConfig cfg;
  InnovationMonitor monitor{cfg};
  // Variance inflated 5x: each packet is a fifth of one, so min_packets needs five times as many.
  const int needed = static_cast<int>(5 * cfg.min_packets);
  for (int k = 0; k < needed - 1; ++k) {
    monitor.add(12.0, 5 * kVar, 1.0, kVar);
    ASSERT_EQ(monitor.statistic(), 0.0) << "packet " << k;
  }
  monitor.add(12.0, 5 * kVar, 1.0, kVar);
  EXPECT_TRUE(monitor.inconsistent());
}

TEST(InnovationMonitor, TheEstimatesOwnUncertaintyTempersTheVerdict) {
  // The same 8 dB bias is no evidence against an estimate whose predicted RSSI is itself 12 dB uncertain.
  InnovationMonitor sure{InnovationMonitorConfig{}}, unsure{InnovationMonitorConfig{}};
  for (int k = 0; k < 30; ++k) {
    sure.add(8.0, kVar, 1.0, kVar);
    unsure.add(8.0, kVar, 144.0, kVar);
  }
  EXPECT_TRUE(sure.inconsistent());
  EXPECT_FALSE(unsure.inconsistent());
}

TEST(InnovationMonitor, TheWindowForgetsOldEvidence) {
  InnovationMonitor monitor{InnovationMonitorConfig{}};
  for (int k = 0; k < 30; ++k) monitor.add(8.0, kVar, 1.0, kVar);
  ASSERT_TRUE(monitor.inconsistent());
  // A window's worth of unbiased packets later, the old bias is gone.
  common::Rng rng(5);
  for (int k = 0; k < 40; ++k) monitor.add(rng.normal(0.0, kSigmaDb), kVar, 1.0, kVar);
  EXPECT_FALSE(monitor.inconsistent());
  monitor.clear();
  EXPECT_EQ(monitor.statistic(), 0.0);
}

TEST(InnovationMonitor, DisabledNeverFlags) {
  InnovationMonitorConfig cfg;
  cfg.enabled = false;
  InnovationMonitor monitor{cfg};
  for (int k = 0; k < 30; ++k) monitor.add(20.0, kVar, 1.0, kVar);
  EXPECT_GT(monitor.statistic(), cfg.threshold);
  EXPECT_FALSE(monitor.inconsistent());
}

}  // namespace
}  // namespace smartobj::core::slam
