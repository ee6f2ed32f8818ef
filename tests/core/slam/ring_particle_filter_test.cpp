#include "core/slam/ring_particle_filter.hpp"

#include <gtest/gtest.h>

#include <Eigen/LU>

#include <algorithm>
#include <cmath>
#include <numbers>
#include <vector>

namespace smartobj::core::slam {
namespace {

// The robot drives a 8 m x 8 m square inside a 12 m x 12 m room, packets every 0.25 m.
Eigen::Vector2d robot_at(int k) {
  const double s = std::fmod(0.25 * k, 32.0);
  const int side = static_cast<int>(s / 8.0);
  const double t = s - 8.0 * side;
  switch (side) {
    case 0: return {2 + t, 2};
    case 1: return {10, 2 + t};
    case 2: return {10 - t, 10};
    default: return {2, 10 - t};
  }
}

struct Fixture {
  explicit Fixture(MeasurementDomain d) : domain(d) {}
  MeasurementDomain domain;
  double sigma_db = 4.0;
  ranging::PathLossModel model;
  EnvironmentBounds bounds{0, 0, 12, 12};
  RingParticleFilter make() const {
    return RingParticleFilter(RingParticleFilterConfig{}, bounds, domain, model,
                              ranging::CalibrationTable::analytic(model, sigma_db), sigma_db);
  }
};

class RingPf : public ::testing::TestWithParam<MeasurementDomain> {};

TEST_P(RingPf, ConvergesOnTrueMoteFromRing) {
  const Fixture fx(GetParam());
  RingParticleFilter pf = fx.make();
  common::Rng rng(11), noise(12);
  const Eigen::Vector2d mote(7.0, 4.5);
  int k = 0;
  for (; k < 400 && !pf.converged(); ++k) {
    const Eigen::Vector2d r = robot_at(k);
    pf.update({r, Eigen::Matrix2d::Zero(), fx.model.expected_dbm((mote - r).norm()) + noise.normal(0, fx.sigma_db)}, rng);
    if (k == 0) {
      // After the first range the cloud is a ring around the robot, not yet a cluster.
      EXPECT_FALSE(pf.converged());
    }
  }
  ASSERT_TRUE(pf.converged()) << "after " << k << " ranges";
  EXPECT_LT((pf.estimate().mean - mote).norm(), 1.0);
  EXPECT_LE(pf.estimate().spread_m, RingParticleFilterConfig{}.max_spread_m);
  EXPECT_GT(pf.estimate().mass, RingParticleFilterConfig{}.min_cluster_mass);
}

TEST_P(RingPf, RecoversWhenFirstRangeIsGrossOutlier) {
  const Fixture fx(GetParam());
  RingParticleFilter pf = fx.make();
  common::Rng rng(21), noise(22);
  const Eigen::Vector2d mote(3.0, 8.0);
  // First packet 25 dB too weak: the ring is ~18 times too far, mostly outside the room.
  const Eigen::Vector2d r0 = robot_at(0);
  pf.update({r0, Eigen::Matrix2d::Zero(), fx.model.expected_dbm((mote - r0).norm()) - 25.0}, rng);
  EXPECT_GT((pf.estimate().mean - mote).norm(), 2.0);
  int k = 1;
  for (; k < 400 && !pf.converged(); ++k) {
    const Eigen::Vector2d r = robot_at(k);
    pf.update({r, Eigen::Matrix2d::Zero(), fx.model.expected_dbm((mote - r).norm()) + noise.normal(0, fx.sigma_db)}, rng);
  }
  ASSERT_TRUE(pf.converged()) << "after " << k << " ranges";
  EXPECT_LT((pf.estimate().mean - mote).norm(), 1.0);
}

// A 10 dB wall splits the room at x = 6; the mote stands behind it for half of the square. Told of the
// wall, the filter finds the mote; with the free-space model the quiet packets from behind the wall push
// it away (the office's failure in bench/slam).
TEST_P(RingPf, KnownWallLossesRemoveTheWallBias) {
  const Fixture fx(GetParam());
  const ranging::WallLossModel wall({{{6, 0}, {6, 12}, 10.0}});
  const Eigen::Vector2d mote(8.0, 6.5);
  auto run = [&](const ranging::WallLossModel& told) {
    RingParticleFilter pf(RingParticleFilterConfig{}, fx.bounds, fx.domain, fx.model,
                          ranging::CalibrationTable::analytic(fx.model, fx.sigma_db), fx.sigma_db, told);
    common::Rng rng(31), noise(32);
    for (int k = 0; k < 400; ++k) {
      const Eigen::Vector2d r = robot_at(k);
      const double p = fx.model.expected_dbm((mote - r).norm()) - wall.loss_db(r, mote) + noise.normal(0, fx.sigma_db);
      pf.update({r, Eigen::Matrix2d::Zero(), p}, rng);
    }
    return (pf.estimate().mean - mote).norm();
  };
  const double known = run(wall), ignored = run({});
  EXPECT_LT(known, 0.6);
  EXPECT_GT(ignored, known + 0.3) << "known " << known << " m, ignored " << ignored << " m";
}

TEST_P(RingPf, PoseUncertaintyWidensTheCloud) {
  const Fixture fx(GetParam());
  RingParticleFilter sure = fx.make(), unsure = fx.make();
  common::Rng r1(3), r2(3);
  const Eigen::Vector2d robot(6, 6), mote(9, 6);
  const double p = fx.model.expected_dbm(3.0);
  sure.update({robot, Eigen::Matrix2d::Zero(), p}, r1);
  unsure.update({robot, Eigen::Matrix2d::Identity() * 1.0, p}, r2);
  // Spread of the radius around the ring.
  auto radial_sd = [&](const RingParticleFilter& pf) {
    double m = 0, m2 = 0;
    for (const auto& q : pf.particles()) {
      const double rho = std::hypot(q.x - robot.x(), q.y - robot.y());
      m += q.weight * rho;
      m2 += q.weight * rho * rho;
    }
    return std::sqrt(m2 - m * m);
  };
  EXPECT_GT(radial_sd(unsure), radial_sd(sure));
  (void)mote;
}

INSTANTIATE_TEST_SUITE_P(BothDomains, RingPf, ::testing::Values(MeasurementDomain::kRange, MeasurementDomain::kDb),
                         [](const auto& info) { return std::string(to_string(info.param)); });

TEST(RingPf, IsDeterministicGivenTheStream) {
  const Fixture fx(MeasurementDomain::kDb);
  RingParticleFilter a = fx.make(), b = fx.make();
  common::Rng ra(5), rb(5);
  for (int k = 0; k < 30; ++k) {
    const RingMeasurement m{robot_at(k), Eigen::Matrix2d::Zero(), -60.0 - 0.1 * k};
    a.update(m, ra);
    b.update(m, rb);
  }
  EXPECT_EQ(a.estimate().mean, b.estimate().mean);
}

}  // namespace
}  // namespace smartobj::core::slam

namespace smartobj::core::slam {
namespace {

// From a straight line the packets cannot tell a mote from its mirror image across the line; the
// likelihood grid sees the mirror, so the filter waits until the robot leaves the line. Over 20 noise
// seeds, because one seed is a coin with 20:1 odds at best: the filter converges once one image is e^3 more
// likely, and in the range domain the bias of inverting eq. (1) sometimes hands that to the mirror (measured
// over 100 seeds: 93 on the mote in the range domain, 98 in dB).
TEST_P(RingPf, WaitsWhileItsMirrorImageIsAsLikely) {
  Fixture fx(GetParam());
  RingParticleFilterConfig cfg;
  cfg.min_lateral_spread_m = 0.0;  // the geometry guard would also wait; test the likelihood check alone
  const Eigen::Vector2d mote(6.0, 8.5);  // mirror image across y = 6: (6, 3.5)
  int on_the_line = 0, on_the_mote = 0;
  constexpr int kSeeds = 20;
  for (int seed = 0; seed < kSeeds; ++seed) {
    RingParticleFilter pf(cfg, fx.bounds, fx.domain, fx.model,
                          ranging::CalibrationTable::analytic(fx.model, fx.sigma_db), fx.sigma_db);
    common::Rng rng(21 + 2 * seed), noise(22 + 2 * seed);
    auto packet = [&](const Eigen::Vector2d& r) {
      pf.update({r, Eigen::Matrix2d::Zero(), fx.model.expected_dbm((mote - r).norm()) + noise.normal(0, fx.sigma_db)},
                rng);
    };
    bool converged_on_line = false;
    for (int k = 0; k <= 40; ++k) {  // along y = 6, x from 1 to 11
      packet({1.0 + 0.25 * k, 6.0});
      converged_on_line = converged_on_line || pf.converged();
    }
    on_the_line += converged_on_line ? 1 : 0;
    for (int k = 0; k < 40 && !pf.converged(); ++k) packet({11.0 - 0.25 * k, 6.0 + 0.1 * k});  // off the line
    ASSERT_TRUE(pf.converged()) << "seed " << seed;
    EXPECT_LE(pf.rival_margin(), -cfg.ambiguity_margin);
    on_the_mote += (pf.estimate().mean - mote).norm() < 1.0 ? 1 : 0;
  }
  EXPECT_LE(on_the_line, 1);  // 1 of 100 in the range domain, 0 in dB
  EXPECT_GE(on_the_mote, 17) << "of " << kSeeds;
}

// From the same line, a disc where the mote is known not to be (a camera searched there) settles the
// mirror ambiguity: the disc loses its weight, and the filter converges on the other image without leaving
// the line. Excluding the true place instead sends it to the mirror: the exclusion is trusted, right or wrong.
TEST_P(RingPf, AnExcludedDiscLeavesTheOtherMirrorImage) {
  const Eigen::Vector2d mote(6.0, 8.5), mirror(6.0, 3.5);
  for (const bool exclude_mirror : {true, false}) {
    SCOPED_TRACE(exclude_mirror ? "mirror excluded" : "true place excluded");
    Fixture fx(GetParam());
    RingParticleFilterConfig cfg;
    cfg.min_lateral_spread_m = 0.0;
    RingParticleFilter pf(cfg, fx.bounds, fx.domain, fx.model,
                          ranging::CalibrationTable::analytic(fx.model, fx.sigma_db), fx.sigma_db);
    common::Rng rng(21), noise(22);
    for (int k = 0; k <= 40; ++k) {
      const Eigen::Vector2d r(1.0 + 0.25 * k, 6.0);
      pf.update({r, Eigen::Matrix2d::Zero(), fx.model.expected_dbm((mote - r).norm()) + noise.normal(0, fx.sigma_db)}, rng);
    }
    ASSERT_FALSE(pf.converged());
    const ExcludedDisc disc{exclude_mirror ? mirror.x() : mote.x(), exclude_mirror ? mirror.y() : mote.y(), 1.5};
    pf.exclude(disc, rng);
    for (const Particle& p : pf.particles())
      if (disc.contains(p.x, p.y)) {
        EXPECT_EQ(p.weight, 0.0) << "particle at (" << p.x << ", " << p.y << ")";
      }
    for (int k = 0; k < 40 && !pf.converged(); ++k) {  // back along the line
      const Eigen::Vector2d r(11.0 - 0.25 * k, 6.0);
      pf.update({r, Eigen::Matrix2d::Zero(), fx.model.expected_dbm((mote - r).norm()) + noise.normal(0, fx.sigma_db)}, rng);
    }
    ASSERT_TRUE(pf.converged());
    EXPECT_LT((pf.estimate().mean - (exclude_mirror ? mote : mirror)).norm(), 1.0);
  }
}

// After the join the filter is the mote's record (RangeOnlySlam): packets given as evidence only enter the
// grid, so a restart draws the cloud from all of them. Here the filter never saw a packet as an update; 200
// packets as evidence, then a restart: one cluster on the mote, equal weights, converged at once.
TEST_P(RingPf, RestartDrawsTheCloudFromAllThePackets) {
  const Fixture fx(GetParam());
  RingParticleFilter pf = fx.make();
  common::Rng rng(31), noise(32);
  const Eigen::Vector2d mote(7.0, 4.5);
  for (int k = 0; k < 200; ++k) {
    const Eigen::Vector2d r = robot_at(k);
    pf.add_evidence({r, Eigen::Matrix2d::Zero(), fx.model.expected_dbm((mote - r).norm()) + noise.normal(0, fx.sigma_db)});
  }
  EXPECT_EQ(pf.updates(), 200);
  EXPECT_TRUE(pf.particles().empty());  // evidence does not touch particles
  pf.restart(rng);
  ASSERT_TRUE(pf.converged());
  EXPECT_LT((pf.estimate().mean - mote).norm(), 0.5);
  EXPECT_NEAR(pf.last_ess(), RingParticleFilterConfig{}.particles, 1e-6);
  // A later packet is an ordinary SIR step on the restarted cloud.
  const Eigen::Vector2d r = robot_at(200);
  pf.update({r, Eigen::Matrix2d::Zero(), fx.model.expected_dbm((mote - r).norm())}, rng);
  EXPECT_LT((pf.estimate().mean - mote).norm(), 0.5);
}

// The grid's posterior mode (what RangeOnlySlam can report for a mote still initialising) is the packets',
// not the particles': two filters on different random streams, fed the same packets, give the same one, on
// the mote, while their clouds differ.
TEST_P(RingPf, ThePosteriorModeDoesNotDependOnTheStream) {
  const Fixture fx(GetParam());
  RingParticleFilter a = fx.make(), b = fx.make();
  common::Rng rng_a(51), rng_b(52), noise(53);
  const Eigen::Vector2d mote(7.0, 4.5);
  for (int k = 0; k < 120; ++k) {
    const Eigen::Vector2d r = robot_at(k);
    const RingMeasurement m{r, Eigen::Matrix2d::Zero(), fx.model.expected_dbm((mote - r).norm()) + noise.normal(0, fx.sigma_db)};
    a.update(m, rng_a);
    b.update(m, rng_b);
  }
  EXPECT_NE(a.estimate().mean, b.estimate().mean);
  const ClusterEstimate ma = a.posterior_mode(), mb = b.posterior_mode();
  EXPECT_EQ(ma.mean, mb.mean);
  EXPECT_EQ(ma.cov, mb.cov);
  EXPECT_LT((ma.mean - mote).norm(), 0.7);
  EXPECT_GT(ma.mass, 0.9);
  EXPECT_LT(ma.spread_m, 1.0);
}

// Restarted along a straight line the grid holds both mirror images: the cloud covers both and does not
// converge; the rival margin at each image is about 0 (both explain the packets equally).
TEST_P(RingPf, ARestartFromAmbiguousPacketsKeepsBothImages) {
  const Fixture fx(GetParam());
  RingParticleFilter pf = fx.make();
  common::Rng rng(41), noise(42);
  const Eigen::Vector2d mote(6.0, 8.5), mirror(6.0, 3.5);
  for (int k = 0; k <= 40; ++k) {
    const Eigen::Vector2d r(1.0 + 0.25 * k, 6.0);
    pf.add_evidence({r, Eigen::Matrix2d::Zero(), fx.model.expected_dbm((mote - r).norm()) + noise.normal(0, fx.sigma_db)});
  }
  pf.restart(rng);
  EXPECT_FALSE(pf.converged());
  double north = 0.0, south = 0.0;
  for (const Particle& p : pf.particles()) (p.y > 6.0 ? north : south) += p.weight;
  EXPECT_GT(north, 0.3);
  EXPECT_GT(south, 0.3);
  EXPECT_LT(std::abs(pf.rival_margin_at(mote)), 0.5);
  EXPECT_LT(std::abs(pf.rival_margin_at(mirror)), 0.5);
}

// Shadowing correlated along the route (AR(1), 2 m decorrelation, packets 0.25 m apart: rho 0.88) plus 2 dB
// of independent noise, as the co-simulated channel draws it. With track_shadowing the cloud must follow the
// exact posterior: its estimate is compared with the posterior mean computed on a 0.1 m grid with the same
// likelihood (ShadowingVariance, checked against the dense Gaussian in correlated_shadowing_test.cpp).
// Measured over these 12 seeds: 0.85 m from the mote on average (the exact posterior mean: 0.65 m), 0.44 m from
// that posterior mean, 10 converged, mean NEES 8.2 (2 expected: the cloud is somewhat narrow).
TEST(RingPf, TrackedShadowingFollowsTheExactPosterior) {
  const ranging::PathLossModel model;
  const EnvironmentBounds bounds{0, 0, 12, 12};
  const double sigma_s = 4.0, sigma_v = 2.0, rho = std::exp(-0.25 / 2.0);
  const Eigen::Vector2d mote(7.0, 4.5);
  RingParticleFilterConfig config;
  config.track_shadowing = true;
  config.independent_noise_db = sigma_v;
  double error = 0.0, off_posterior = 0.0, nees = 0.0;
  int converged = 0;
  const int seeds = 12;
  for (int seed = 0; seed < seeds; ++seed) {
    RingParticleFilter pf(config, bounds, MeasurementDomain::kDb, model, ranging::CalibrationTable::analytic(model, sigma_s),
                          sigma_s);
    common::Rng rng(100 + seed), noise(200 + seed);
    std::vector<RingMeasurement> packets;
    double shadow = noise.normal(0.0, sigma_s);
    for (int k = 0; k < 256; ++k) {
      if (k > 0) shadow = rho * shadow + std::sqrt(1.0 - rho * rho) * noise.normal(0.0, sigma_s);
      const Eigen::Vector2d r = robot_at(k);
      RingMeasurement m{r, Eigen::Matrix2d::Zero(), model.expected_dbm((mote - r).norm()) + shadow + noise.normal(0.0, sigma_v)};
      m.shadowing_rho = k > 0 ? rho : 0.0;
      m.noise_variance_scale = k > 0 ? (1.0 + rho) / (1.0 - rho) : 1.0;  // the information it is worth
      pf.update(m, rng);
      packets.push_back(m);
    }
    // The exact posterior mean under a uniform prior.
    std::vector<std::pair<Eigen::Vector2d, double>> cells;
    double best = -1e300;
    for (double x = 0.05; x < 12.0; x += 0.1) {
      for (double y = 0.05; y < 12.0; y += 0.1) {
        ShadowingVariance var(sigma_s, sigma_v);
        double ll = 0.0, mu = 0.0;
        for (std::size_t k = 0; k < packets.size(); ++k) {
          if (k > 0) {
            var.predict(rho);
            mu *= rho;
          }
          const double e = packets[k].rssi_dbm - model.expected_dbm((Eigen::Vector2d(x, y) - packets[k].robot_xy).norm());
          const double nu = e - mu, s = var.innovation_variance();
          ll += -0.5 * nu * nu / s;  // log s is the same at every cell
          mu += var.gain() * nu;
          var.update();
        }
        cells.push_back({{x, y}, ll});
        best = std::max(best, ll);
      }
    }
    Eigen::Vector2d mean = Eigen::Vector2d::Zero();
    double total = 0.0;
    for (const auto& [p, ll] : cells) {
      mean += std::exp(ll - best) * p;
      total += std::exp(ll - best);
    }
    mean /= total;
    error += (pf.estimate().mean - mote).norm() / seeds;
    off_posterior += (pf.estimate().mean - mean).norm() / seeds;
    if (pf.converged()) ++converged;
    const Eigen::Vector2d d = pf.estimate().mean - mote;
    nees += d.dot(pf.estimate().cov.inverse() * d) / seeds;
  }
  EXPECT_LT(error, 1.0);
  EXPECT_LT(off_posterior, 0.6);
  EXPECT_GE(converged, 8);
  // The cloud's own covariance must be about its error: a filter that forgets to carry the shadowing
  // (each packet then counted as independent) lands as near but with a cloud ~10x too narrow (NEES 149).
  EXPECT_LT(nees, 20.0);
}

TEST(EnvironmentBounds, ExcludedDiscsAreOutsideAndTakeTheirArea) {
  EnvironmentBounds b{0, 0, 10, 10};
  EXPECT_DOUBLE_EQ(b.free_area(), 100.0);
  b.excluded.push_back({5, 5, 1});
  b.excluded.push_back({0, 0, 2});  // a quarter of it inside the box
  EXPECT_FALSE(b.contains(5.5, 5.5));
  EXPECT_FALSE(b.contains(0.5, 0.5));
  EXPECT_TRUE(b.contains(7, 7));
  EXPECT_TRUE(b.in_box(5, 5));
  EXPECT_NEAR(b.free_area(), 100.0 - std::numbers::pi - std::numbers::pi, 0.1);
}

}  // namespace
}  // namespace smartobj::core::slam
