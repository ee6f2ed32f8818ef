#include "sim/scoring/slam_crlb.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "core/common/rng.hpp"
#include "sim/scoring/crlb.hpp"

namespace smartobj::sim::scoring {
namespace {

using core::common::Point2D;
using core::common::Pose2D;
using core::common::Time;

const std::map<std::uint16_t, Point2D> kMotes = {{1, {3.0, 2.0}}, {2, {-1.0, 4.0}}};

// A robot driving a 4 m square at 0.3 m/s, turning on the spot at the corners, odometry at 10 Hz and a
// packet from each mote every `packet_every` ticks. Only the truth matters to the bound.
core::slam::ReplayLog square_run(int packet_every = 1) {
  core::slam::ReplayLog log;
  log.truth_motes = kMotes;
  Pose2D pose{0.0, 0.0, 0.0};
  Time t = Time::zero();
  log.truth_poses.push_back({t, pose});
  int tick = 0;
  auto step = [&](double d, double dtheta) {
    pose = core::slam::apply_odometry(pose, d, dtheta);
    t += Time::ms(100);
    log.events.emplace_back(core::ports::OdometryIncrement{t, d, dtheta});
    log.truth_poses.push_back({t, pose});
    if (++tick % packet_every != 0) return;
    for (const auto& [id, m] : kMotes) log.events.emplace_back(core::slam::RangeObservation{t, id, -60.0});
  };
  for (int side = 0; side < 4; ++side) {
    for (int i = 0; i < 133; ++i) step(0.03, 0.0);
    for (int i = 0; i < 10; ++i) step(0.0, std::numbers::pi / 20);
  }
  return log;
}

std::vector<Point2D> packet_positions(const core::slam::ReplayLog& log, std::uint16_t id) {
  std::vector<Point2D> out;
  std::size_t k = 0;
  for (const auto& e : log.events) {
    const auto* o = std::get_if<core::slam::RangeObservation>(&e);
    if (!o || o->mote_id != id) continue;
    while (k + 1 < log.truth_poses.size() && log.truth_poses[k + 1].time <= o->time) ++k;
    out.push_back({log.truth_poses[k].pose.x, log.truth_poses[k].pose.y});
  }
  return out;
}

core::slam::MotionNoise no_odometry_noise() {
  core::slam::MotionNoise n;
  n.d_var_per_m = n.d_var_per_rad = n.theta_var_per_rad = n.theta_var_per_m = 0.0;
  return n;
}

TEST(SlamCrlb, WithAnExactPathItIsTheKnownPathBound) {
  const auto log = square_run();
  SlamBoundModel m;
  m.odometry = no_odometry_noise();
  m.sigma_db = 4.0;
  const auto bound = slam_crlb_rms(log, m);
  ASSERT_EQ(bound.size(), 2u);
  // The register's 1 dB rounding adds 1/12 dB^2 to each packet's variance.
  const double sigma_eff = std::sqrt(16.0 + 1.0 / 12.0);
  for (const auto& [id, b] : bound)
    EXPECT_NEAR(b, rss_crlb_rms(packet_positions(log, id), kMotes.at(id), sigma_eff, m.n_p), 1e-3 * b) << id;
}

TEST(SlamCrlb, WithAnExactPathAndCorrelatedShadowingItIsTheWhitenedBound) {
  const auto log = square_run(10);  // a packet every 0.3 m: rho = 0.74 at 1 m decorrelation
  SlamBoundModel m;
  m.odometry = no_odometry_noise();
  m.decorrelation_m = 1.0;
  const auto bound = slam_crlb_rms(log, m);
  for (const auto& [id, b] : bound) {
    const double whitened = rss_crlb_rms_correlated(packet_positions(log, id), kMotes.at(id), 4.0, m.n_p, 1.0);
    // Not equal: the rounding noise on top of the AR(1) shadowing adds a little information on the turns,
    // where the shadowing repeats.
    EXPECT_NEAR(b, whitened, 0.05 * whitened) << id;
    EXPECT_GT(b, 1.2 * rss_crlb_rms(packet_positions(log, id), kMotes.at(id), 4.0, m.n_p)) << id;
  }
}

TEST(SlamCrlb, AnUnknownPathCostsAccuracyAndMoreNoiseCostsMore) {
  const auto log = square_run();
  SlamBoundModel exact, noisy, noisier;
  exact.odometry = no_odometry_noise();
  noisier.odometry.d_var_per_m *= 4.0;
  noisier.odometry.theta_var_per_m *= 4.0;
  noisier.odometry.theta_var_per_rad *= 4.0;
  const auto a = slam_crlb_rms(log, exact), b = slam_crlb_rms(log, noisy), c = slam_crlb_rms(log, noisier);
  for (const auto& [id, v] : a) {
    EXPECT_GT(b.at(id), 1.05 * v) << id;
    EXPECT_GT(c.at(id), 1.05 * b.at(id)) << id;
  }
}

TEST(SlamCrlb, WheelRandomWalkIsTheMotionNoiseLawOnStraightLegsAndTurns) {
  // On straight legs and turns on the spot the wheel law is linear in |d| and |dtheta| as MotionNoise is:
  // var(d) = s^2 |d| / 2 + s^2 b |dtheta| / 4, var(dtheta) = 2 s^2 |d| / b^2 + s^2 |dtheta| / b.
  const auto log = square_run();
  const double s2 = 0.004 * 0.004, b = 0.33;
  SlamBoundModel wheels, law;
  wheels.wheels = WheelRandomWalk{0.004, b};
  law.odometry.d_var_per_m = s2 / 2.0;
  law.odometry.d_var_per_rad = s2 * b / 4.0;
  law.odometry.theta_var_per_m = 2.0 * s2 / (b * b);
  law.odometry.theta_var_per_rad = s2 / b;
  law.odometry.d_var_floor = law.odometry.theta_var_floor = 0.0;
  const auto a = slam_crlb_rms(log, wheels), c = slam_crlb_rms(log, law);
  for (const auto& [id, v] : a) EXPECT_NEAR(v, c.at(id), 1e-6 * v) << id;
}

TEST(SlamCrlb, ACameraFixTiesTheMoteToTheRobotsUncertainty) {
  auto log = square_run();
  SlamBoundModel m;
  const auto radio_only = slam_crlb_rms(log, m);
  // A near-exact fix of mote 1 from the start, where the robot's pose is known: the mote is known too.
  core::slam::CameraFix fix{Time::zero(), 1, std::hypot(3.0, 2.0), std::atan2(2.0, 3.0), 1e-4, 1e-5};
  log.events.insert(log.events.begin(), fix);
  auto with_fix = slam_crlb_rms(log, m);
  EXPECT_LT(with_fix.at(1), 1e-3);
  EXPECT_LE(with_fix.at(2), radio_only.at(2) * (1.0 + 1e-9));  // and mote 2 gains through the robot path
  m.camera_fixes = false;
  EXPECT_DOUBLE_EQ(slam_crlb_rms(log, m).at(1), radio_only.at(1));
  // The same fix at the end, after the path has drifted: the mote is only as well known as the robot.
  log.events.erase(log.events.begin());
  const Pose2D end = log.truth_poses.back().pose;
  fix.time = log.truth_poses.back().time;
  fix.range_m = std::hypot(3.0 - end.x, 2.0 - end.y);
  log.events.push_back(fix);
  m.camera_fixes = true;
  with_fix = slam_crlb_rms(log, m);
  EXPECT_GT(with_fix.at(1), 0.01);
  EXPECT_LT(with_fix.at(1), radio_only.at(1));
}

// Camera fixes of mote 1 and compass headings every 2 s whose errors have sigmas `actual`, stating `stated`.
core::slam::ReplayLog with_noisy_fixes(core::slam::ReplayLog log, double actual_scale, double stated_scale) {
  core::common::Rng rng(11);
  std::vector<core::slam::ReplayEvent> events;
  std::size_t k = 0;
  int tick = 0;
  for (const auto& e : log.events) {
    events.push_back(e);
    const auto* inc = std::get_if<core::ports::OdometryIncrement>(&e);
    if (!inc || ++tick % 20 != 0) continue;
    while (k + 1 < log.truth_poses.size() && log.truth_poses[k + 1].time <= inc->time) ++k;
    const Pose2D at = log.truth_poses[k].pose;
    const Point2D m = kMotes.at(1);
    const double d = std::hypot(m.x - at.x, m.y - at.y);
    const double bearing = std::atan2(m.y - at.y, m.x - at.x) - at.theta;
    events.emplace_back(core::slam::CameraFix{inc->time, 1, d * (1.0 + rng.normal(0.0, 0.05 * actual_scale)),
                                              bearing + rng.normal(0.0, 0.01 * actual_scale), 0.05 * stated_scale * d,
                                              0.01 * stated_scale});
    events.emplace_back(core::slam::HeadingFix{inc->time, at.theta + rng.normal(0.0, 0.005 * actual_scale),
                                               0.005 * stated_scale});
  }
  log.events = std::move(events);
  return log;
}

// A bound must take the data's noise, not the noise the fixes state: fixes that overstate their sigma three
// times get the bound of fixes that state it right, and the stated noise gives a looser (larger) one.
TEST(SlamCrlb, FixesAreBoundedWithTheirMeasuredNoiseNotTheStatedOne) {
  const auto overstated = with_noisy_fixes(square_run(), 1.0, 3.0);
  const auto honest = with_noisy_fixes(square_run(), 1.0, 1.0);
  SlamBoundModel stated_model;
  stated_model.fix_noise = SlamBoundModel::FixNoise::kStated;
  const auto measured = slam_crlb_rms(overstated, SlamBoundModel{});
  const auto truthful = slam_crlb_rms(honest, stated_model);
  const auto stated = slam_crlb_rms(overstated, stated_model);
  for (const std::uint16_t id : {1, 2}) {
    // The fixes' sample rms is within about 15 % of their sigma (over 40 fixes).
    EXPECT_NEAR(measured.at(id), truthful.at(id), 0.2 * truthful.at(id)) << id;
    EXPECT_GT(stated.at(id), measured.at(id)) << id;
  }
  EXPECT_GT(stated.at(1), 1.3 * measured.at(1));  // the mote the fixes are of
}

TEST(SlamCrlb, MotesNeverHeardAreAbsentAndALogWithoutTruthIsAnError) {
  auto log = square_run();
  log.truth_motes[9] = {1.0, 1.0};
  const auto bound = slam_crlb_rms(log, SlamBoundModel{});
  EXPECT_EQ(bound.count(9), 0u);
  EXPECT_EQ(bound.size(), 2u);
  log.truth_poses.clear();
  EXPECT_THROW(slam_crlb_rms(log, SlamBoundModel{}), std::invalid_argument);
}

}  // namespace
}  // namespace smartobj::sim::scoring
