#include "bench/slam/synthetic_source.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>

namespace smartobj::bench::slam {

using core::common::Point2D;
using core::common::Pose2D;
using core::common::Rng;
using core::common::Time;

SyntheticConfig hall_config() {
  SyntheticConfig c;
  c.name = "hall";
  c.bounds = {0.0, 0.0, 20.0, 20.0};
  for (int lane = 0; lane < 5; ++lane) {
    const double x = 2.0 + 4.0 * lane;
    const bool up = lane % 2 == 0;
    c.route.push_back({x, up ? 2.0 : 18.0});
    c.route.push_back({x, up ? 18.0 : 2.0});
  }
  return c;
}

SyntheticConfig yard_ranging_config() {
  SyntheticConfig c;
  c.name = "yard_ranging";
  c.bounds = {0.0, 0.0, 60.0, 40.0};
  for (int lap = 0; lap < 2; ++lap)
    for (const Point2D& p : {Point2D{5, 5}, Point2D{20, 5}, Point2D{20, 15}, Point2D{5, 15}}) c.route.push_back(p);
  c.route.push_back({5, 5});
  c.motes = 4;
  c.max_motes = 8;
  c.min_route_distance_m = 20.0;
  c.ranging.enabled = true;
  c.ranging.outlier_probability = 0.02;
  c.ranging.scale = 0.05;
  return c;
}

SyntheticConfig office_config() {
  SyntheticConfig c;
  c.name = "office";
  c.bounds = {0.0, 0.0, 10.0, 8.0};
  // Corridor y in [3, 5]; rooms x in [0, 10/3], [10/3, 20/3], [20/3, 10] on both sides; 0.9 m doors.
  const double w = 10.0 / 3.0, door = 0.45;
  for (int room = 0; room < 3; ++room) {
    const double xc = w * (room + 0.5), x0 = w * room, x1 = w * (room + 1);
    for (double y : {3.0, 5.0}) {
      c.walls.push_back({{x0, y}, {xc - door, y}});
      c.walls.push_back({{xc + door, y}, {x1, y}});
    }
    if (room > 0) {
      c.walls.push_back({{x0, 0.0}, {x0, 3.0}});
      c.walls.push_back({{x0, 5.0}, {x0, 8.0}});
    }
  }
  c.wall_loss_db = 3.0;
  c.route.push_back({0.6, 4.0});
  for (int room = 0; room < 3; ++room) {
    const double xc = w * (room + 0.5);
    c.route.push_back({xc, 4.0});
    // Into the upper room, a loop around its middle, back out; then the same below.
    for (double sgn : {1.0, -1.0}) {
      const double yd = 4.0 + sgn * 1.5, yf = 4.0 + sgn * 3.0;
      c.route.push_back({xc, yd});
      c.route.push_back({xc + 1.0, yd + sgn * 0.5});
      c.route.push_back({xc + 1.0, yf});
      c.route.push_back({xc - 1.0, yf});
      c.route.push_back({xc - 1.0, yd + sgn * 0.5});
      c.route.push_back({xc, yd});
      c.route.push_back({xc, 4.0});
    }
  }
  c.route.push_back({9.4, 4.0});
  c.speed_mps = 0.3;
  return c;
}

namespace {

double cross(const Point2D& o, const Point2D& a, const Point2D& b) {
  return (a.x - o.x) * (b.y - o.y) - (a.y - o.y) * (b.x - o.x);
}

double segment_distance(const Point2D& p, const Point2D& a, const Point2D& b) {
  const double vx = b.x - a.x, vy = b.y - a.y, len2 = vx * vx + vy * vy;
  const double t = len2 > 0.0 ? std::clamp(((p.x - a.x) * vx + (p.y - a.y) * vy) / len2, 0.0, 1.0) : 0.0;
  return std::hypot(p.x - (a.x + t * vx), p.y - (a.y + t * vy));
}

}  // namespace

int walls_crossed(const std::vector<Wall>& walls, const Point2D& p, const Point2D& q) {
  int n = 0;
  for (const auto& w : walls) {
    const double d1 = cross(w.a, w.b, p), d2 = cross(w.a, w.b, q);
    const double d3 = cross(p, q, w.a), d4 = cross(p, q, w.b);
    if (((d1 > 0) != (d2 > 0)) && ((d3 > 0) != (d4 > 0)) && d1 != 0 && d2 != 0) ++n;
  }
  return n;
}

core::slam::ReplayLog SyntheticSource::generate(std::uint64_t seed, double sigma_db) const {
  const SyntheticConfig& c = config_;
  // Separate named streams: the mote layout, the odometry noise and the shadowing never share numbers, so a
  // change in one does not reshuffle the others (common random numbers across variants and code changes).
  Rng layout = Rng::stream(seed, c.name + ".layout");
  Rng odo = Rng::stream(seed, c.name + ".odometry");
  Rng shadow = Rng::stream(seed, c.name + ".shadowing");

  core::slam::ReplayLog log;
  log.meta.emplace_back("source", "synthetic." + c.name);
  log.meta.emplace_back("seed", std::to_string(seed));
  log.meta.emplace_back("sigma_db", std::to_string(sigma_db));
  log.meta.emplace_back("bounds_m", std::to_string(c.bounds.min_x) + "," + std::to_string(c.bounds.min_y) + "," +
                                        std::to_string(c.bounds.max_x) + "," + std::to_string(c.bounds.max_y));
  std::vector<Point2D> motes;
  const int count = c.max_motes > c.motes
                        ? c.motes + static_cast<int>(layout.uniform_int(static_cast<std::uint64_t>(c.max_motes - c.motes + 1)))
                        : c.motes;
  auto far_enough = [&](const Point2D& m) {
    for (std::size_t k = 0; k + 1 < c.route.size(); ++k)
      if (segment_distance(m, c.route[k], c.route[k + 1]) < c.min_route_distance_m) return false;
    return true;
  };
  for (int i = 0; i < count; ++i) {
    Point2D m;
    do {
      m = {layout.uniform(c.bounds.min_x + c.mote_margin_m, c.bounds.max_x - c.mote_margin_m),
           layout.uniform(c.bounds.min_y + c.mote_margin_m, c.bounds.max_y - c.mote_margin_m)};
    } while (c.min_route_distance_m > 0.0 && !far_enough(m));
    motes.push_back(m);
    log.truth_motes[static_cast<std::uint16_t>(i + 1)] = m;
  }
  if (c.ranging.enabled) log.meta.emplace_back("sensor.kind", "gaussian_range");

  Pose2D pose{c.route[0].x, c.route[0].y,
              std::atan2(c.route[1].y - c.route[0].y, c.route[1].x - c.route[0].x)};
  const Time dt = Time::from_seconds(c.odometry_period_s);
  const auto hello_every = std::max<std::int64_t>(1, std::llround(c.hello_period_s / c.odometry_period_s));
  Time t = Time::zero();
  log.truth_poses.push_back({t, pose});
  std::int64_t tick = 0;
  std::size_t target = 1;
  while (target < c.route.size()) {
    // True increment for this tick: turn towards the waypoint first, then drive.
    const Point2D goal = c.route[target];
    const double dx = goal.x - pose.x, dy = goal.y - pose.y;
    const double dist = std::hypot(dx, dy);
    double d = 0.0, dth = 0.0;
    if (dist < 1e-6) {
      ++target;
      continue;
    }
    const double herr = core::common::wrap_angle(std::atan2(dy, dx) - pose.theta);
    const double max_turn = c.turn_rate_rps * c.odometry_period_s;
    if (std::abs(herr) > 1e-9) {
      dth = std::clamp(herr, -max_turn, max_turn);
    } else {
      d = std::min(dist, c.speed_mps * c.odometry_period_s);
    }
    pose = core::slam::apply_odometry(pose, d, dth);
    if (dth != 0.0 && std::abs(herr - dth) < 1e-12) pose.theta = std::atan2(dy, dx);  // exact alignment
    if (d == dist) {
      pose.x = goal.x;
      pose.y = goal.y;
      ++target;
    }
    t += dt;
    ++tick;
    // Measured increment = truth + noise with the variance law the filter assumes.
    const Eigen::Matrix2d q = core::slam::odometry_noise(c.odometry_noise, d, dth);
    log.events.emplace_back(core::ports::OdometryIncrement{t, d + odo.normal(0.0, std::sqrt(q(0, 0))),
                                                           dth + odo.normal(0.0, std::sqrt(q(1, 1)))});
    log.truth_poses.push_back({t, pose});
    if (tick % hello_every != 0) continue;
    for (std::size_t i = 0; i < motes.size(); ++i) {
      const Point2D r{pose.x, pose.y};
      if (c.ranging.enabled) {
        const sim::radio::RangingConfig& g = c.ranging;
        const double d = core::common::distance(r, motes[i]);
        double z = (1.0 + g.scale) * d + g.bias_m + shadow.normal(0.0, g.sigma_m + g.sigma_per_m * d);
        if (shadow.uniform() < g.outlier_probability) z += shadow.uniform(0.0, g.outlier_max_m);
        log.events.emplace_back(core::slam::RangeRecord{t, static_cast<std::uint16_t>(i + 1), std::max(z, g.min_range_m)});
        continue;
      }
      const double dm = std::max(core::common::distance(r, motes[i]), 0.1);
      double p = c.path_loss.expected_dbm(dm) - c.wall_loss_db * walls_crossed(c.walls, r, motes[i]) +
                 shadow.normal(0.0, sigma_db);
      if (p < c.sensitivity_dbm) continue;
      // The CC2420 register: 1 dB steps, int8.
      const double reg = std::clamp(std::round(p - c.path_loss.rssi_offset_dbm), -128.0, 127.0);
      log.events.emplace_back(core::slam::RangeObservation{t, static_cast<std::uint16_t>(i + 1),
                                                           reg + c.path_loss.rssi_offset_dbm});
    }
  }
  return log;
}

}  // namespace smartobj::bench::slam
