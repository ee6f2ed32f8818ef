#include "core/slam/range_only_slam.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <vector>

namespace smartobj::core::slam {
namespace {

using common::Time;

// Square route in a 12 m room; motes 1 and 2 exist, only mote 1 ever answers.
void drive(RangeOnlySlam& slam, int steps, common::Rng& noise, const Eigen::Vector2d& mote, std::uint16_t id) {
  const ranging::PathLossModel model;
  common::Pose2D truth = slam.config().initial_pose;
  for (int k = 1; k <= steps; ++k) {
    const double dth = (k % 40 == 0) ? std::numbers::pi / 2 : 0.0;
    const double d = dth == 0.0 ? 0.2 : 0.0;
    truth = apply_odometry(truth, d, dth);
    slam.predict({Time::ms(100 * k), d, dth});
    const double dist = (mote - Eigen::Vector2d(truth.x, truth.y)).norm();
    slam.observe({Time::ms(100 * k), id, model.expected_dbm(dist) + noise.normal(0, 3.0)});
  }
}

// The 12 m room of drive(), the robot starting at (2, 2) facing +x.
RangeOnlySlamConfig room_config() {
  RangeOnlySlamConfig cfg;
  cfg.bounds = {0, 0, 12, 12};
  cfg.initial_pose = {2, 2, 0};
  return cfg;
}

// track_shadowing gives each mote a shadowing state in the EKF, [x, y, s], where the particle filter tracks
// it too: particle-filter initialisation in the dB domain. The range domain and the trilateration baseline
// keep the inflated variances and two entries per mote.
TEST(RangeOnlySlam, TrackedShadowingAddsAStateOnlyWithParticleFiltersInDb) {
  struct Case {
    InitMethod init;
    MeasurementDomain domain;
    bool tracked;
  };
  for (const Case c : {Case{InitMethod::kParticleFilter, MeasurementDomain::kDb, true},
                       Case{InitMethod::kParticleFilter, MeasurementDomain::kRange, false},
                       Case{InitMethod::kTrilateration, MeasurementDomain::kDb, false}}) {
    RangeOnlySlamConfig cfg = room_config();
    cfg.track_shadowing = true;
    cfg.shadowing_decorrelation_m = 0.5;
    cfg.init = c.init;
    cfg.domain = c.domain;
    RangeOnlySlam slam(cfg, common::Rng::stream(1, "slam"));
    common::Rng noise(2);
    drive(slam, 400, noise, {6, 7}, 1);
    EXPECT_EQ(slam.ekf().has_shadowing_states(), c.tracked) << to_string(c.init);
    ASSERT_TRUE(slam.ekf().has_mote(1)) << to_string(c.init);
    EXPECT_EQ(slam.ekf().dimension(), c.tracked ? 6u : 5u) << to_string(c.init);
    if (c.tracked) {
      EXPECT_LT((slam.mote(1)->mean - Eigen::Vector2d(6, 7)).norm(), 1.0);
      const Eigen::Index s = 5;  // the mote's shadowing state
      EXPECT_GT(slam.ekf().covariance()(s, s), 0.0);
      EXPECT_LT(slam.ekf().covariance()(s, s), cfg.sigma_db * cfg.sigma_db);  // the packets told it something
    }
  }
}

TEST(RangeOnlySlam, MoteNeverHeardNeverEntersTheState) {
  RangeOnlySlamConfig cfg = room_config();
  RangeOnlySlam slam(cfg, common::Rng::stream(1, "slam"));
  common::Rng noise(2);
  drive(slam, 400, noise, {6, 7}, 1);
  const auto motes = slam.motes();
  ASSERT_EQ(motes.size(), 1u);
  EXPECT_EQ(motes[0].id, 1);
  EXPECT_FALSE(slam.mote(2).has_value());
  EXPECT_FALSE(slam.ekf().has_mote(2));
  EXPECT_TRUE(motes[0].initialised);
  EXPECT_EQ(slam.ekf().dimension(), 5u);
  EXPECT_LT((motes[0].mean - Eigen::Vector2d(6, 7)).norm(), 1.0);
  EXPECT_TRUE(slam.particle_clouds().empty());  // the cloud is gone once the mote joined
}

TEST(RangeOnlySlam, CloudIsVisibleWhileInitialising) {
  RangeOnlySlamConfig cfg = room_config();
  RangeOnlySlam slam(cfg, common::Rng::stream(1, "slam"));
  common::Rng noise(2);
  drive(slam, 3, noise, {6, 7}, 4);
  const auto clouds = slam.particle_clouds();
  ASSERT_EQ(clouds.size(), 1u);
  EXPECT_EQ(clouds[0].id, 4);
  EXPECT_EQ(clouds[0].particles.size(), static_cast<std::size_t>(cfg.particle_filter.particles));
  EXPECT_FALSE(slam.mote(4)->initialised);
}

// Packets heard while the robot stands still share one shadowing draw: with a decorrelation distance the
// filter uses the first and ignores the rest, instead of shrinking the mote's covariance a hundredfold.
TEST(RangeOnlySlam, PacketsFromOneSpotAreOneMeasurementWhenShadowingIsCorrelated) {
  auto final_mote_variance = [](double decorrelation_m) {
    RangeOnlySlamConfig cfg = room_config();
    cfg.shadowing_decorrelation_m = decorrelation_m;
    RangeOnlySlam slam(cfg, common::Rng::stream(1, "slam"));
    EXPECT_TRUE(slam.add_known_mote(1, {6, 2}, Eigen::Matrix2d::Identity(), Time::zero()));
    const ranging::PathLossModel model;
    for (int k = 1; k <= 100; ++k) slam.observe({Time::ms(100 * k), 1, model.expected_dbm(4.0)});
    EXPECT_EQ(slam.mote(1)->observations, 100);
    return slam.mote(1)->cov(0, 0);
  };
  const double independent = final_mote_variance(0.0), correlated = final_mote_variance(2.0);
  EXPECT_LT(independent, 0.2);  // 100 "independent" packets: the range direction collapses
  EXPECT_GT(correlated, 0.5);   // one packet's worth: still about the prior of 1 m^2
}

// Moving on decorrelates: packets 0.2 m apart are all used, each weighed by its correlation with the
// previous one (variance x 20 at 2 m), so the mote converges as it would with 20x fewer packets.
TEST(RangeOnlySlam, DecorrelationWeighsPacketsByTheDistanceTravelled) {
  RangeOnlySlamConfig cfg = room_config();
  cfg.shadowing_decorrelation_m = 2.0;
  RangeOnlySlam slam(cfg, common::Rng::stream(1, "slam"));
  common::Rng noise(2);
  drive(slam, 2000, noise, {6, 7}, 1);
  ASSERT_TRUE(slam.mote(1)->initialised);
  EXPECT_GT(slam.mote(1)->init_time->seconds(), 10.0);  // 100+ packets: about 10 packets of information
  EXPECT_LT((slam.mote(1)->mean - Eigen::Vector2d(6, 7)).norm(), 1.0);
}

// A camera fix moves a mote the radio placed 2 m off to where the camera sees it, and with it the
// mote's uncertainty shrinks to the camera's.
TEST(RangeOnlySlam, CameraFixCorrectsAMoteInTheMap) {
  RangeOnlySlamConfig cfg = room_config();
  RangeOnlySlam slam(cfg, common::Rng::stream(1, "slam"));
  ASSERT_TRUE(slam.add_known_mote(3, {5, 4}, Eigen::Matrix2d::Identity() * 1.0, Time::zero()));
  // The object is really at (4, 2): 2 m straight ahead.
  for (int k = 0; k < 3; ++k) ASSERT_TRUE(slam.observe_fix({Time::s(1), 3, 2.0, 0.0, 0.1, 0.02}));
  const MoteEstimate m = *slam.mote(3);
  EXPECT_LT((m.mean - Eigen::Vector2d(4, 2)).norm(), 0.2) << m.mean.transpose();  // from 2.2 m off
  EXPECT_LT(m.cov.trace(), 0.05);
  EXPECT_FALSE(slam.observe_fix({Time::s(1), 9, 2.0, 0.0, 0.1, 0.02}));  // never heard
  EXPECT_FALSE(slam.observe_fix({Time::s(1), 3, std::nan(""), 0.0, 0.1, 0.02}));
}

// A mote still in its particle filter joins the map from the camera at once.
TEST(RangeOnlySlam, CameraFixInitialisesAPendingMote) {
  RangeOnlySlamConfig cfg = room_config();
  RangeOnlySlam slam(cfg, common::Rng::stream(1, "slam"));
  common::Rng noise(2);
  drive(slam, 3, noise, {6, 7}, 4);
  ASSERT_FALSE(slam.mote(4)->initialised);
  const common::Pose2D p = slam.pose();
  const double range = std::hypot(6 - p.x, 7 - p.y), bearing = std::atan2(7 - p.y, 6 - p.x) - p.theta;
  ASSERT_TRUE(slam.observe_fix({Time::s(1), 4, range, bearing, 0.1, 0.02}));
  EXPECT_TRUE(slam.mote(4)->initialised);
  EXPECT_LT((slam.mote(4)->mean - Eigen::Vector2d(6, 7)).norm(), 0.05);
  EXPECT_TRUE(slam.particle_clouds().empty());
}

TEST(RangeOnlySlam, TrilaterationBaselineInitialises) {
  RangeOnlySlamConfig cfg = room_config();
  cfg.init = InitMethod::kTrilateration;
  RangeOnlySlam slam(cfg, common::Rng::stream(1, "slam"));
  common::Rng noise(3);
  drive(slam, 400, noise, {6, 7}, 1);
  const auto m = slam.mote(1);
  ASSERT_TRUE(m.has_value());
  EXPECT_TRUE(m->initialised);
  EXPECT_TRUE(slam.particle_clouds().empty());
}

}  // namespace
}  // namespace smartobj::core::slam

namespace smartobj::core::slam {
namespace {

// A mote put in the map 5 m from where it is (a wrong mode, or an object moved since): its innovations
// are biased from the first packet; the monitor takes it out and the particle filter finds it.
TEST(RangeOnlySlam, AMoteInTheWrongPlaceIsReinitialisedAndFound) {
  const Eigen::Vector2d truth(6, 7);
  for (const bool reinitialise : {true, false}) {
    RangeOnlySlamConfig cfg = room_config();
    cfg.reinitialisation.enabled = reinitialise;
    RangeOnlySlam slam(cfg, common::Rng::stream(1, "slam"));
    ASSERT_TRUE(slam.add_known_mote(1, Eigen::Vector2d(10, 11), Eigen::Matrix2d::Identity() * 0.09, Time::ms(0)));
    common::Rng noise(2);
    drive(slam, 600, noise, truth, 1);
    const auto m = slam.mote(1);
    ASSERT_TRUE(m.has_value());
    if (reinitialise) {
      EXPECT_GE(m->reinitialisations, 1);
      EXPECT_TRUE(m->initialised);
      EXPECT_LT((m->mean - truth).norm(), 1.0);
    } else {
      EXPECT_EQ(m->reinitialisations, 0);
      EXPECT_GT((m->mean - truth).norm(), 1.5);  // what the monitor is for
    }
  }
}

// A mote in the map outside the building, 2 m beyond the room's east wall, leaves the map at its first packet
// and is initialised again; 0.3 m beyond it (within RangeOnlySlamConfig::left_environment_margin_m: a mote on the wall estimated a
// little outside) it stays, and so does the far one with re-initialisation off.
TEST(RangeOnlySlam, AMoteMappedOutsideTheEnvironmentIsReinitialised) {
  struct Case {
    Eigen::Vector2d mapped;
    bool reinitialise;
    int expected;
  };
  for (const Case& c : {Case{{14.0, 6.0}, true, 1}, Case{{12.3, 6.0}, true, 0}, Case{{14.0, 6.0}, false, 0}}) {
    RangeOnlySlamConfig cfg = room_config();
    cfg.reinitialisation.enabled = c.reinitialise;
    RangeOnlySlam slam(cfg, common::Rng::stream(1, "slam"));
    ASSERT_TRUE(slam.add_known_mote(1, c.mapped, Eigen::Matrix2d::Identity() * 0.01, Time::ms(0)));
    const ranging::PathLossModel model;
    slam.observe({Time::ms(100), 1, model.expected_dbm((c.mapped - Eigen::Vector2d(2, 2)).norm())});
    const auto m = slam.mote(1);
    ASSERT_TRUE(m.has_value());
    EXPECT_EQ(m->reinitialisations, c.expected) << c.mapped.transpose();
    EXPECT_EQ(m->initialised, c.expected == 0) << c.mapped.transpose();
  }
}

// Along a straight line a mote and its mirror image across it explain the packets equally; with the join's
// safeguards off (the rival test, the lateral spread, a single cluster) the particle filter joins on one of them, here
// (noise seed chosen for it, asserted) the mirror image. The robot then drives up the room's east side
// and back along its north side, where the packets tell the two apart. The innovation monitor is silenced;
// what re-initialises the mote is its likelihood grid, whose packets now put it 5 m away
// (RangeOnlySlamConfig::rival_margin), and the new cloud, drawn from that grid, lies on the mote. With
// rival_margin 0 nothing re-initialises it.
TEST(RangeOnlySlam, AMoteOutexplainedByItsPacketsElsewhereIsReinitialised) {
  const Eigen::Vector2d mote(6.0, 8.5), mirror(6.0, 3.5);
  for (const double rival_margin : {6.0, 0.0}) {
    SCOPED_TRACE(testing::Message() << "rival_margin " << rival_margin);
    RangeOnlySlamConfig cfg = room_config();
    cfg.initial_pose = {1, 6, 0};
    cfg.particle_filter.ambiguity_margin = 0.0;
    cfg.particle_filter.min_lateral_spread_m = 0.0;
    cfg.particle_filter.min_cluster_mass = 0.4;  // the heavier of the two images is enough
    cfg.reinitialisation.threshold = std::numeric_limits<double>::infinity();
    cfg.rival_margin = rival_margin;
    RangeOnlySlam slam(cfg, common::Rng::stream(2, "slam"));
    // Known anchors hold the robot, as the other motes do in the office; alone, the mote would drag the
    // robot's estimate to fit it.
    const std::vector<Eigen::Vector2d> anchors{{1, 1}, {11, 1}, {1, 11}};
    for (std::size_t a = 0; a < anchors.size(); ++a)
      ASSERT_TRUE(slam.add_known_mote(static_cast<std::uint16_t>(2 + a), anchors[a], Eigen::Matrix2d::Identity() * 1e-4,
                                      Time::zero()));
    const ranging::PathLossModel model;
    common::Rng noise(102);
    common::Pose2D truth = cfg.initial_pose;
    int k = 0;
    auto leg = [&](int steps, double turn_first) {
      for (int i = 0; i < steps; ++i) {
        ++k;
        const double dth = i == 0 ? turn_first : 0.0, d = i == 0 && turn_first != 0.0 ? 0.0 : 0.2;
        truth = apply_odometry(truth, d, dth);
        slam.predict({Time::ms(100 * k), d, dth});
        const Eigen::Vector2d at(truth.x, truth.y);
        slam.observe({Time::ms(100 * k), 1, model.expected_dbm((mote - at).norm()) + noise.normal(0, 3.0)});
        for (std::size_t a = 0; a < anchors.size(); ++a)
          slam.observe({Time::ms(100 * k), static_cast<std::uint16_t>(2 + a),
                        model.expected_dbm((anchors[a] - at).norm()) + noise.normal(0, 3.0)});
      }
    };
    leg(50, 0.0);  // (1, 6) -> (11, 6)
    ASSERT_TRUE(slam.mote(1)->initialised);
    ASSERT_LT((slam.mote(1)->mean - mirror).norm(), 1.0) << slam.mote(1)->mean.transpose();
    leg(21, std::numbers::pi / 2);  // up to (11, 10)
    leg(51, std::numbers::pi / 2);  // west to (1, 10)
    const MoteEstimate m = *slam.mote(1);
    if (rival_margin > 0.0) {
      EXPECT_GE(m.reinitialisations, 1);
      EXPECT_TRUE(m.initialised);
      EXPECT_LT((m.mean - mote).norm(), 1.0) << m.mean.transpose();
    } else {
      EXPECT_EQ(m.reinitialisations, 0);
      EXPECT_GT((m.mean - mote).norm(), 1.5) << m.mean.transpose();
    }
  }
}

TEST(RangeOnlySlam, ARightMoteIsNotReinitialised) {
  RangeOnlySlam slam(room_config(), common::Rng::stream(1, "slam"));
  common::Rng noise(2);
  drive(slam, 1200, noise, {6, 7}, 1);
  ASSERT_TRUE(slam.mote(1)->initialised);
  EXPECT_EQ(slam.mote(1)->reinitialisations, 0);
}

// The same wrong mote, excluded from where it is mapped (a camera searched there and did not see its
// object) after 5 packets, before the monitor can have a verdict: it leaves the map at once and the
// particle filter finds it. The monitor stays on, as in the office, to catch a wrong re-convergence.
TEST(RangeOnlySlam, AnExcludedMoteLeavesTheMapAndIsFoundElsewhere) {
  const Eigen::Vector2d truth(6, 7), wrong(10, 11);
  RangeOnlySlam slam(room_config(), common::Rng::stream(1, "slam"));
  ASSERT_TRUE(slam.add_known_mote(1, wrong, Eigen::Matrix2d::Identity() * 0.09, Time::ms(0)));
  common::Rng noise(2);
  drive(slam, 5, noise, truth, 1);
  ASSERT_TRUE(slam.mote(1)->initialised);
  ASSERT_EQ(slam.mote(1)->reinitialisations, 0);
  const Eigen::Vector2d before = slam.mote(1)->mean;
  ASSERT_GT((before - truth).norm(), 1.5);
  EXPECT_TRUE(slam.exclude({Time::ms(600), 1, before.x(), before.y(), 1.0}));
  EXPECT_FALSE(slam.mote(1)->initialised);
  EXPECT_FALSE(slam.ekf().has_mote(1));
  EXPECT_EQ(slam.mote(1)->reinitialisations, 1);
  drive(slam, 600, noise, truth, 1);
  ASSERT_TRUE(slam.mote(1)->initialised);
  EXPECT_LT((slam.mote(1)->mean - truth).norm(), 1.0);
}

TEST(RangeOnlySlam, AnExclusionAwayFromTheEstimateOnlyNarrowsThePrior) {
  RangeOnlySlam slam(room_config(), common::Rng::stream(1, "slam"));
  common::Rng noise(2);
  drive(slam, 400, noise, {6, 7}, 1);
  ASSERT_TRUE(slam.mote(1)->initialised);
  const Eigen::Vector2d before = slam.mote(1)->mean;
  EXPECT_TRUE(slam.exclude({Time::ms(40000), 1, 2.0, 10.0, 1.0}));
  EXPECT_TRUE(slam.mote(1)->initialised);
  EXPECT_EQ(slam.mote(1)->reinitialisations, 0);
  EXPECT_EQ(slam.mote(1)->mean, before);
}

// A disc that would leave the mote less than a tenth of the room is refused and changes nothing: with
// nowhere left, every particle would weigh zero and the filter would never converge.
TEST(RangeOnlySlam, AnExclusionThatLeavesTheMoteNowhereIsRefused) {
  RangeOnlySlam slam(room_config(), common::Rng::stream(1, "slam"));
  common::Rng noise(2);
  drive(slam, 5, noise, {6, 7}, 1);
  EXPECT_FALSE(slam.exclude({Time::ms(600), 1, 6.0, 6.0, 100.0}));
  EXPECT_FALSE(slam.exclude({Time::ms(600), 1, 6.0, 6.0, 1e200}));
  EXPECT_FALSE(slam.exclude({Time::ms(600), 1, 6.0, 6.0, 7.5}));  // the room's corners are 8.5 m out: 4 % free
  EXPECT_TRUE(slam.exclude({Time::ms(600), 1, 0.0, 0.0, 2.0}));   // a corner of the room
  drive(slam, 600, noise, {6, 7}, 1);
  ASSERT_TRUE(slam.mote(1)->initialised);
  EXPECT_LT((slam.mote(1)->mean - Eigen::Vector2d(6, 7)).norm(), 1.0);
}

// The trilateration baseline keeps its published form, but a fix inside a disc is refused like one outside
// the room: with the disc around the truth, no fix near the truth enters the map.
TEST(RangeOnlySlam, TrilaterationDoesNotPlaceAMoteInAnExcludedDisc) {
  const Eigen::Vector2d truth(6, 7);
  for (const bool excluded : {false, true}) {
    RangeOnlySlamConfig cfg = room_config();
    cfg.init = InitMethod::kTrilateration;
    RangeOnlySlam slam(cfg, common::Rng::stream(1, "slam"));
    common::Rng noise(2);
    drive(slam, 1, noise, truth, 1);
    if (excluded) {
      ASSERT_TRUE(slam.exclude({Time::ms(150), 1, truth.x(), truth.y(), 2.0}));
    }
    drive(slam, 400, noise, truth, 1);
    const auto m = slam.mote(1);
    ASSERT_TRUE(m.has_value());
    if (!excluded) {
      ASSERT_TRUE(m->initialised);
      EXPECT_LT((m->mean - truth).norm(), 2.0);  // the control: without the disc it is placed there
    } else if (m->initialised) {
      EXPECT_GE((m->mean - truth).norm(), 2.0 - 1e-9);
    }
  }
}

TEST(RangeOnlySlam, ExclusionsOfUnheardMotesOrDegenerateDiscsAreRefused) {
  RangeOnlySlam slam(room_config(), common::Rng::stream(1, "slam"));
  common::Rng noise(2);
  drive(slam, 5, noise, {6, 7}, 1);
  EXPECT_FALSE(slam.exclude({Time::ms(600), 2, 6.0, 7.0, 1.0}));  // never heard
  EXPECT_FALSE(slam.exclude({Time::ms(600), 1, 6.0, 7.0, 0.0}));
  EXPECT_FALSE(slam.exclude({Time::ms(600), 1, std::nan(""), 7.0, 1.0}));
  EXPECT_FALSE(slam.exclude({Time::ms(600), 1, 6.0, 7.0, std::numeric_limits<double>::infinity()}));
  EXPECT_FALSE(slam.mote(2).has_value());
  EXPECT_TRUE(slam.exclude({Time::ms(600), 1, 6.0, 7.0, 1.0}));  // a pending mote: its particle filter
  const std::vector<ParticleCloud> clouds = slam.particle_clouds();
  ASSERT_EQ(clouds.size(), 1u);
  for (const Particle& p : clouds[0].particles)
    if (std::hypot(p.x - 6.0, p.y - 7.0) < 1.0) {
      EXPECT_EQ(p.weight, 0.0);
    }
}

}  // namespace
}  // namespace smartobj::core::slam
