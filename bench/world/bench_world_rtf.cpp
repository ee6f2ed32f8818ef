// Physics real-time factor: the office world driven around its waypoint loop by a pure-pursuit
// follower for 10 simulated minutes under the discrete-event kernel (physics 100 Hz, odometry 50 Hz,
// controller 20 Hz, as in a run), printing simulated seconds per wall second. By default the follower
// steers on the TRUE pose so the robot keeps to the route (odometry is still integrated, to show its
// drift); with --steer-on-odometry it steers on dead reckoning, drifts and hits walls, which measures
// the cost of contacts.
//
// Usage: bench_world_rtf [SIMULATED_SECONDS] [--steer-on-odometry]   (default 600 s, true pose)
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <string_view>

#include "bench/world/allocation_counter.hpp"
#include "bench/world/office_world.hpp"
#include "core/common/pose2d.hpp"
#include "sim/kernel/random_streams.hpp"
#include "sim/kernel/simulator.hpp"
#include "sim/world/world.hpp"

namespace {

using smartobj::core::common::Point2D;
using smartobj::core::common::Pose2D;
using smartobj::core::common::Time;
using smartobj::core::common::wrap_angle;

// Pure pursuit toward the current waypoint; turns in place when the waypoint is well off the nose.
class PurePursuit {
 public:
  explicit PurePursuit(const smartobj::sim::scenario::Scenario& s)
      : route_(s.route), base_(s.robot.wheel_base_m) {}

  void command(const Pose2D& pose, double& left, double& right) {
    Point2D goal = route_.waypoints[index_];
    if (std::hypot(goal.x - pose.x, goal.y - pose.y) < route_.goal_tolerance_m) {
      index_ = (index_ + 1) % route_.waypoints.size();
      if (index_ == 0) ++laps_;
      goal = route_.waypoints[index_];
    }
    const double dx = goal.x - pose.x, dy = goal.y - pose.y;
    const double alpha = wrap_angle(std::atan2(dy, dx) - pose.theta);
    double v = route_.cruise_speed_mps, omega;
    if (std::abs(alpha) > 0.8) {
      v = 0.0;
      omega = std::copysign(1.2, alpha);
    } else {
      const double lookahead = std::max(std::hypot(dx, dy), 0.3);
      omega = std::clamp(v * 2.0 * std::sin(alpha) / lookahead, -1.5, 1.5);
    }
    left = v - omega * base_ / 2.0;
    right = v + omega * base_ / 2.0;
  }
  int laps() const { return laps_; }

 private:
  smartobj::sim::scenario::Route route_;
  double base_;
  std::size_t index_ = 0;
  int laps_ = 0;
};

}  // namespace

int main(int argc, char** argv) {
  double sim_seconds = 600.0;
  bool steer_on_odometry = false;
  for (int i = 1; i < argc; ++i) {
    const std::string_view arg(argv[i]);
    if (arg == "--steer-on-odometry") {
      steer_on_odometry = true;
      continue;
    }
    char* end = nullptr;
    sim_seconds = std::strtod(argv[i], &end);
    if (end == argv[i] || *end != '\0' || !(sim_seconds > 0.0)) {
      std::fprintf(stderr, "bench_world_rtf: expected SIMULATED_SECONDS > 0 or --steer-on-odometry, got '%s'\n",
                   argv[i]);
      return 1;
    }
  }
  const auto scenario = smartobj::bench::world::office_scenario();
  const smartobj::sim::kernel::RandomStreams streams(scenario.run.seed);
  smartobj::sim::world::World world(scenario, streams.stream("world.encoders"));
  smartobj::sim::kernel::Simulator sim;
  PurePursuit follower(scenario);
  Pose2D odometry = scenario.robot.start;
  std::size_t step_allocations = 0, steps = 0, steps_in_contact = 0;

  const Time dt = Time::from_seconds(scenario.run.physics_step_s);
  sim.schedule_periodic(dt, dt, [&] {
    const std::size_t before = smartobj::bench::allocation_count();
    world.step(scenario.run.physics_step_s);
    step_allocations += smartobj::bench::allocation_count() - before;
    ++steps;
    steps_in_contact += world.in_contact() ? 1 : 0;
  });
  sim.schedule_periodic(Time::ms(20), Time::ms(20), [&] {
    const auto inc = world.take_odometry(sim.now());
    const double mid = odometry.theta + inc.delta_theta_rad / 2.0;
    odometry.x += inc.delta_distance_m * std::cos(mid);
    odometry.y += inc.delta_distance_m * std::sin(mid);
    odometry.theta = wrap_angle(odometry.theta + inc.delta_theta_rad);
  });
  sim.schedule_periodic(Time::zero(), Time::ms(50), [&] {
    double left = 0.0, right = 0.0;
    follower.command(steer_on_odometry ? odometry : world.pose(), left, right);
    world.set_wheel_speeds(left, right);
  });

  const auto wall_start = std::chrono::steady_clock::now();
  sim.run_until(Time::from_seconds(sim_seconds));
  const double wall_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - wall_start).count();

  const Pose2D truth = world.pose();
  std::printf("bench_world_rtf: office %gx%g m, %zu static obstacles, step %g ms, steering on %s\n",
              scenario.bounds.max.x - scenario.bounds.min.x, scenario.bounds.max.y - scenario.bounds.min.y,
              world.obstacles().size(), scenario.run.physics_step_s * 1e3, steer_on_odometry ? "odometry" : "truth");
  std::printf("sim_time_s          %.1f\n", sim_seconds);
  std::printf("wall_time_s         %.4f\n", wall_s);
  std::printf("real_time_factor    %.0f\n", sim_seconds / wall_s);
  std::printf("us_per_step         %.3f   (including the kernel's dispatch and the controller)\n",
              wall_s * 1e6 / static_cast<double>(steps));
  std::printf("steps               %zu\n", steps);
  std::printf("allocations_in_step %zu\n", step_allocations);
  std::printf("laps                %d\n", follower.laps());
  std::printf("distance_m          %.2f\n", world.distance_travelled_m());
  std::printf("contacts            %llu\n", static_cast<unsigned long long>(world.contact_count()));
  std::printf("steps_in_contact    %zu\n", steps_in_contact);
  std::printf("odometry_final_error_m %.3f\n", std::hypot(truth.x - odometry.x, truth.y - odometry.y));
  return 0;
}
