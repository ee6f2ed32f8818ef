#pragma once
// The physical world of a run: a top-down, zero-gravity Box2D world holding the static obstacles of the
// scenario and the robot, a dynamic box driven by two wheels. It implements the Drive port; the
// co-simulator calls step() as a periodic event and take_odometry() at the odometry rate.
//
// Wheel model: each wheel's ground speed is the motor speed (commanded, ramped, clamped) times its
// true radius scale; the wheels sit at +-(true base)/2 on the body's axle through its centre. Each step
// the tyres push the body toward the wheel-implied forward and angular velocity and cancel its sideways
// velocity (the top-down car pattern), with impulses bounded by a traction force mu * m * g, so against
// a wall the contact wins and the robot stops or slides along it.
//
// Encoders: a wheel's travel is the body's velocity projected at its contact point (forward axis) times
// dt. A stalled robot's wheels therefore turn with the body, i.e. they do not spin in place: the odometry
// of a robot pushing a wall shows (almost) no motion. Wheel slip beyond that is the random error.
#include <cstddef>
#include <cstdint>
#include <memory>
#include <vector>

#include "core/common/pose2d.hpp"
#include "core/common/rng.hpp"
#include "core/common/time.hpp"
#include "core/ports/drive.hpp"
#include "core/ports/odometry.hpp"
#include "sim/scenario/scenario.hpp"
#include "sim/world/pose_history.hpp"
#include "sim/world/static_geometry.hpp"
#include "sim/world/wheel_encoders.hpp"

namespace smartobj::sim::world {

struct WorldConfig {
  StaticGeometryConfig geometry;
  double history_s = 5.0;        // span of the pose history at the scenario's physics step
  double traction_mu = 0.8;      // tyre-floor friction: bounds the driving and sideways impulses
  double body_friction = 0.3;    // robot body against walls and furniture (sliding along a wall)
  int velocity_iterations = 8;   // Box2D's recommended values
  int position_iterations = 3;
  Time start_time = Time::zero();
};

struct BodyVelocity {
  double v_mps = 0.0;      // along the robot's heading
  double omega_rps = 0.0;  // counter-clockwise
};

struct RayHit {
  Point2D point;          // where the ray enters the obstacle
  double fraction = 0.0;  // along a -> b, in [0, 1]
  std::size_t obstacle = 0;  // index into World::obstacles()
};

class World final : public core::ports::Drive {
 public:
  // `rng` drives the encoders' random error. Throws std::invalid_argument with a message naming the
  // field for inconsistent robot parameters or degenerate geometry (see build_static_geometry).
  World(const scenario::Scenario& scenario, core::common::Rng rng, WorldConfig options = {});
  ~World() override;
  World(World&&) noexcept;
  World& operator=(World&&) noexcept;
  World(const World&) = delete;
  World& operator=(const World&) = delete;

  // Drive port: wheel-speed set points [m/s at the nominal radius].
  void set_wheel_speeds(double left_mps, double right_mps) override;

  // Advances the physics by dt_s (> 0; throws otherwise), then the encoders, then records the pose.
  void step(double dt_s);
  Time now() const;

  // Ground truth.
  Pose2D pose() const;
  BodyVelocity velocity() const;
  double distance_travelled_m() const;   // path length of the body centre
  std::uint64_t contact_count() const;   // contacts begun between the robot and any obstacle
  bool in_contact() const;               // touching an obstacle now
  double motor_left_mps() const;         // the motor controller's current (ramped) speeds
  double motor_right_mps() const;

  // Pose history; pose_at clamps outside the buffer (see PoseHistory).
  const PoseHistory& history() const;
  Pose2D pose_at(Time t) const { return history().pose_at(t); }

  // Odometry since the previous call, from the encoders and the nominal geometry.
  core::ports::OdometryIncrement take_odometry(Time now);
  WheelTicks encoder_ticks() const;

  // Faults (sim/faults). The robot carried to `pose`, at rest; the encoders count nothing of it.
  void teleport(const Pose2D& pose);
  // A floor patch where the body moves (1 - slip) of what the wheels roll, the encoders counting all of it.
  // Returns its id; patches are axis-aligned rectangles, the robot's centre decides.
  std::size_t add_slip_patch(Point2D min, Point2D max, double slip);
  void remove_slip_patch(std::size_t id);
  // A solid box the robot collides with but nothing else knows of (not in obstacles(), nor ray_cast): a
  // person or a closed door. Returns its id.
  std::size_t add_blockage(Point2D min, Point2D max);
  void remove_blockage(std::size_t id);
  // The obstacle of scenario object `object_index` (if it is one) moved to `pose`.
  void move_object(std::size_t object_index, const Pose2D& pose);

  // Static obstacles, for drawing and queries.
  const std::vector<Obstacle>& obstacles() const;
  // Static obstacles the segment a -> b enters, nearest first (the robot is ignored). A ray starting
  // inside an obstacle does not report that one. Where consecutive segments of one wall overlap (at a
  // corner) a crossing is reported once, so a radio model can add one loss per hit.
  std::vector<RayHit> ray_cast(Point2D a, Point2D b) const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace smartobj::sim::world
