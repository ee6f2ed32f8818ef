#include "sim/world/world.hpp"

#include <box2d/b2_distance.h>
#include <box2d/box2d.h>

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>

#include "sim/world/wheel_motors.hpp"

namespace smartobj::sim::world {
namespace {

constexpr double kGravity = 9.81;  // only for the traction force: the simulation itself is top-down
// Fixture user data: obstacle index + 1, so 0 marks the robot; a fault's blockage is outside the list.
constexpr std::uintptr_t kRobotTag = 0;
constexpr std::uintptr_t kBlockageTag = ~std::uintptr_t{0};

double positive(double v, const std::string& name) {
  if (!(v > 0.0) || !std::isfinite(v)) {
    throw std::invalid_argument(name + " is " + std::to_string(v) + ", expected a finite value > 0");
  }
  return v;
}

b2Vec2 vec(double x, double y) { return b2Vec2(static_cast<float>(x), static_cast<float>(y)); }

void add_obstacle_fixture(b2Body* ground, const Obstacle& o, std::size_t index) {
  b2FixtureDef fd;
  fd.friction = 0.5f;
  fd.userData.pointer = static_cast<std::uintptr_t>(index) + 1;
  if (o.shape == ObstacleShape::kCircle) {
    b2CircleShape circle;
    circle.m_p = vec(o.pose.x, o.pose.y);
    circle.m_radius = static_cast<float>(o.radius_m);
    fd.shape = &circle;
    ground->CreateFixture(&fd);
  } else {
    b2PolygonShape box;
    box.SetAsBox(static_cast<float>(o.half_x_m), static_cast<float>(o.half_y_m), vec(o.pose.x, o.pose.y),
                 static_cast<float>(o.pose.theta));
    fd.shape = &box;
    ground->CreateFixture(&fd);
  }
}

// The robot's body must start clear of every obstacle: Box2D would otherwise shove it out on the
// first step, somewhere the scenario never said. Geometric overlap (Box2D's skins excluded).
void check_start_is_free(b2Fixture* robot_fixture, b2Body* ground, const std::vector<Obstacle>& obstacles,
                         const scenario::Robot& robot) {
  b2DistanceProxy body;
  body.Set(robot_fixture->GetShape(), 0);
  for (b2Fixture* f = ground->GetFixtureList(); f != nullptr; f = f->GetNext()) {
    b2DistanceInput input;
    input.proxyA = body;
    input.proxyB.Set(f->GetShape(), 0);
    input.transformA = robot_fixture->GetBody()->GetTransform();
    input.transformB = ground->GetTransform();
    input.useRadii = false;
    b2SimplexCache cache;
    cache.count = 0;
    b2DistanceOutput output;
    b2Distance(&output, &cache, &input);
    const float margin = f->GetShape()->GetType() == b2Shape::e_circle ? f->GetShape()->m_radius : 0.0f;
    if (output.distance < margin + 1e-4f) {
      const Obstacle& o = obstacles[f->GetUserData().pointer - 1];
      throw std::invalid_argument("robot.start (" + std::to_string(robot.start.x) + ", " +
                                  std::to_string(robot.start.y) + ") puts the robot's body inside " + o.name);
    }
  }
}

// Collects every static fixture the ray enters; Box2D's order is deterministic but not sorted.
class AllHits final : public b2RayCastCallback {
 public:
  explicit AllHits(std::vector<RayHit>& out) : out_(out) {}
  float ReportFixture(b2Fixture* fixture, const b2Vec2& point, const b2Vec2&, float fraction) override {
    const std::uintptr_t tag = fixture->GetUserData().pointer;
    if (tag == kRobotTag || tag == kBlockageTag) return -1.0f;  // filter out, keep the ray's length
    out_.push_back({{point.x, point.y}, fraction, static_cast<std::size_t>(tag - 1)});
    return 1.0f;
  }

 private:
  std::vector<RayHit>& out_;
};

}  // namespace

struct World::Impl final : b2ContactListener {
  Impl(const scenario::Scenario& s, core::common::Rng rng, WorldConfig opt);

  void BeginContact(b2Contact* contact) override {
    if (involves_robot(contact)) {
      ++contacts;
      ++touching;
    }
  }
  void EndContact(b2Contact* contact) override {
    if (involves_robot(contact)) --touching;
  }
  bool involves_robot(b2Contact* c) const { return c->GetFixtureA() == robot_fixture || c->GetFixtureB() == robot_fixture; }

  void apply_traction(double v_des, double omega_des, double dt);
  double forward_speed() const;
  Pose2D pose() const {
    const b2Vec2 p = robot->GetPosition();
    return {p.x, p.y, core::common::wrap_angle(robot->GetAngle())};
  }

  WorldConfig options;
  std::vector<Obstacle> obstacles;
  b2World world{b2Vec2(0.0f, 0.0f)};
  b2Body* robot = nullptr;
  b2Fixture* robot_fixture = nullptr;
  WheelMotors motors;
  WheelEncoders encoders;
  PoseHistory history;
  double left_scale, right_scale, true_base_m, traction_force_n;
  Time now;
  double distance_m = 0.0;
  std::uint64_t contacts = 0;
  int touching = 0;
  b2Vec2 last_position;
  double last_dt = 0.0;
  b2Body* ground = nullptr;
  struct SlipPatch {
    Point2D min, max;
    double slip;
    bool active;
  };
  std::vector<SlipPatch> slip_patches;
  std::vector<b2Fixture*> blockages;  // null once removed
  double slip_here() const {
    const b2Vec2 p = robot->GetPosition();
    double slip = 0.0;
    for (const auto& patch : slip_patches)
      if (patch.active && p.x >= patch.min.x && p.x <= patch.max.x && p.y >= patch.min.y && p.y <= patch.max.y)
        slip = std::max(slip, patch.slip);
    return slip;
  }
};

World::Impl::Impl(const scenario::Scenario& s, core::common::Rng rng, WorldConfig opt)
    : options(opt),
      obstacles(build_static_geometry(s, opt.geometry)),
      motors(positive(s.robot.max_wheel_speed_mps, "robot.max_wheel_speed_mps"),
             positive(s.robot.max_wheel_accel_mps2, "robot.max_wheel_accel_mps2")),
      encoders(s.robot, rng),
      history(static_cast<std::size_t>(std::ceil(positive(opt.history_s, "world history_s") /
                                                 positive(s.run.physics_step_s, "run.physics_step_s"))) + 1),
      left_scale(positive(s.robot.odometry_error.left_radius_scale, "robot.odometry_error.left_radius_scale")),
      right_scale(positive(s.robot.odometry_error.right_radius_scale, "robot.odometry_error.right_radius_scale")),
      true_base_m(positive(s.robot.wheel_base_m, "robot.wheel_base_m") *
                  positive(s.robot.odometry_error.wheel_base_scale, "robot.odometry_error.wheel_base_scale")),
      traction_force_n(positive(opt.traction_mu, "world traction_mu") * positive(s.robot.mass_kg, "robot.mass_kg") *
                       kGravity),
      now(opt.start_time) {
  const scenario::Robot& r = s.robot;
  const double length = positive(r.body_length_m, "robot.body_length_m");
  const double width = positive(r.body_width_m, "robot.body_width_m");
  if (opt.velocity_iterations < 1 || opt.position_iterations < 1) {
    throw std::invalid_argument("world solver iterations must be >= 1");
  }

  b2BodyDef ground_def;  // static by default
  ground = world.CreateBody(&ground_def);
  for (std::size_t i = 0; i < obstacles.size(); ++i) add_obstacle_fixture(ground, obstacles[i], i);

  b2BodyDef body_def;
  body_def.type = b2_dynamicBody;
  body_def.position = vec(r.start.x, r.start.y);
  body_def.angle = static_cast<float>(r.start.theta);
  body_def.allowSleep = false;  // it is driven every step; waking rules would only add branches
  robot = world.CreateBody(&body_def);
  b2PolygonShape box;
  box.SetAsBox(static_cast<float>(length / 2.0), static_cast<float>(width / 2.0));
  b2FixtureDef fd;
  fd.shape = &box;
  fd.density = static_cast<float>(r.mass_kg / (length * width));
  fd.friction = static_cast<float>(opt.body_friction);
  fd.restitution = 0.0f;
  fd.userData.pointer = kRobotTag;
  robot_fixture = robot->CreateFixture(&fd);
  check_start_is_free(robot_fixture, ground, obstacles, r);
  world.SetContactListener(this);
  last_position = robot->GetPosition();
  history.push(now, pose());
}

// Top-down car pattern: one angular impulse drives the turn rate, bounded by the torque both wheels'
// traction gives at +-base/2; one linear impulse cancels the sideways velocity and drives the forward
// velocity toward the wheels' speed, bounded by the traction force (a friction circle). "Forward" is the
// heading at mid-step: Box2D moves the body along its velocity and then turns it, so a velocity along
// the start-of-step heading would spiral outward on an arc (forward Euler); the mid-step chord is the
// exact arc's direction.
void World::Impl::apply_traction(double v_des, double omega_des, double dt) {
  const double ja_max = traction_force_n * dt * true_base_m / 2.0;
  const double ja = std::clamp(robot->GetInertia() * (omega_des - robot->GetAngularVelocity()), -ja_max, ja_max);
  robot->ApplyAngularImpulse(static_cast<float>(ja), true);

  const double mid_heading = robot->GetAngle() + robot->GetAngularVelocity() * dt / 2.0;
  const b2Vec2 fwd = vec(std::cos(mid_heading), std::sin(mid_heading));
  const b2Vec2 side(-fwd.y, fwd.x);
  const b2Vec2 vel = robot->GetLinearVelocity();
  const double mass = robot->GetMass();
  double jf = mass * (v_des - b2Dot(vel, fwd));
  double js = -mass * b2Dot(vel, side);
  const double j_max = traction_force_n * dt;
  const double j = std::hypot(jf, js);
  if (j > j_max) {
    jf *= j_max / j;
    js *= j_max / j;
  }
  robot->ApplyLinearImpulseToCenter(static_cast<float>(jf) * fwd + static_cast<float>(js) * side, true);
}

double World::Impl::forward_speed() const {
  // Along the heading of the last step's middle, where the velocity was aimed (see apply_traction).
  const double mid_heading = robot->GetAngle() - robot->GetAngularVelocity() * last_dt / 2.0;
  return b2Dot(robot->GetLinearVelocity(), vec(std::cos(mid_heading), std::sin(mid_heading)));
}

World::World(const scenario::Scenario& scenario, core::common::Rng rng, WorldConfig options)
    : impl_(std::make_unique<Impl>(scenario, rng, options)) {}
World::~World() = default;
World::World(World&&) noexcept = default;
World& World::operator=(World&&) noexcept = default;

void World::set_wheel_speeds(double left_mps, double right_mps) { impl_->motors.set_targets(left_mps, right_mps); }

void World::step(double dt_s) {
  if (!(dt_s > 0.0) || !std::isfinite(dt_s)) {
    throw std::invalid_argument("World::step: dt must be a finite value > 0, got " + std::to_string(dt_s));
  }
  Impl& m = *impl_;
  m.motors.update(dt_s);
  // On a slippery patch the tyres roll (1 - slip) of the wheels' turning over the floor; off one, exactly as before.
  const double slip = m.slip_patches.empty() ? 0.0 : m.slip_here();
  const double grip = 1.0 - slip;
  double ground_left = m.motors.left_mps() * m.left_scale;
  double ground_right = m.motors.right_mps() * m.right_scale;
  if (slip > 0.0) {
    ground_left *= grip;
    ground_right *= grip;
  }
  m.apply_traction((ground_left + ground_right) / 2.0, (ground_right - ground_left) / m.true_base_m, dt_s);
  m.world.Step(static_cast<float>(dt_s), m.options.velocity_iterations, m.options.position_iterations);

  // Box2D integrates the position with the post-solve velocity, so this is the step's rolling.
  m.last_dt = dt_s;
  const double v = m.forward_speed();
  const double half_turn = m.robot->GetAngularVelocity() * m.true_base_m / 2.0;
  if (slip > 0.0) m.encoders.add_travel((v - half_turn) * dt_s / grip, (v + half_turn) * dt_s / grip);
  else m.encoders.add_travel((v - half_turn) * dt_s, (v + half_turn) * dt_s);

  const b2Vec2 p = m.robot->GetPosition();
  m.distance_m += std::hypot(static_cast<double>(p.x) - m.last_position.x, static_cast<double>(p.y) - m.last_position.y);
  m.last_position = p;
  m.now += Time::from_seconds(dt_s);
  m.history.push(m.now, m.pose());
}

Time World::now() const { return impl_->now; }
Pose2D World::pose() const { return impl_->pose(); }
BodyVelocity World::velocity() const {
  return {impl_->forward_speed(), impl_->robot->GetAngularVelocity()};
}
double World::distance_travelled_m() const { return impl_->distance_m; }
std::uint64_t World::contact_count() const { return impl_->contacts; }
bool World::in_contact() const { return impl_->touching > 0; }
double World::motor_left_mps() const { return impl_->motors.left_mps(); }
double World::motor_right_mps() const { return impl_->motors.right_mps(); }
const PoseHistory& World::history() const { return impl_->history; }
core::ports::OdometryIncrement World::take_odometry(Time now) { return impl_->encoders.take_odometry(now); }
WheelTicks World::encoder_ticks() const { return impl_->encoders.ticks(); }
const std::vector<Obstacle>& World::obstacles() const { return impl_->obstacles; }

void World::teleport(const Pose2D& pose) {
  Impl& m = *impl_;
  m.robot->SetTransform(vec(pose.x, pose.y), static_cast<float>(pose.theta));
  m.robot->SetLinearVelocity(b2Vec2(0.0f, 0.0f));
  m.robot->SetAngularVelocity(0.0f);
  m.last_position = m.robot->GetPosition();  // carried, not driven: no distance travelled
  m.history.push(m.now, m.pose());
}

std::size_t World::add_slip_patch(Point2D min, Point2D max, double slip) {
  if (!(slip > 0.0 && slip < 1.0)) throw std::invalid_argument("slip must be in (0, 1), got " + std::to_string(slip));
  impl_->slip_patches.push_back({min, max, slip, true});
  return impl_->slip_patches.size() - 1;
}

void World::remove_slip_patch(std::size_t id) { impl_->slip_patches.at(id).active = false; }

std::size_t World::add_blockage(Point2D min, Point2D max) {
  Impl& m = *impl_;
  b2PolygonShape box;
  box.SetAsBox(static_cast<float>((max.x - min.x) / 2), static_cast<float>((max.y - min.y) / 2),
               vec((min.x + max.x) / 2, (min.y + max.y) / 2), 0.0f);
  b2FixtureDef fd;
  fd.friction = 0.5f;
  fd.shape = &box;
  fd.userData.pointer = kBlockageTag;
  m.blockages.push_back(m.ground->CreateFixture(&fd));
  return m.blockages.size() - 1;
}

void World::remove_blockage(std::size_t id) {
  Impl& m = *impl_;
  if (b2Fixture*& f = m.blockages.at(id)) {
    m.ground->DestroyFixture(f);
    f = nullptr;
  }
}

void World::move_object(std::size_t object_index, const Pose2D& pose) {
  Impl& m = *impl_;
  for (std::size_t i = 0; i < m.obstacles.size(); ++i) {
    Obstacle& o = m.obstacles[i];
    if (o.kind != ObstacleKind::kObject || o.source_index != object_index) continue;
    for (b2Fixture* f = m.ground->GetFixtureList(); f != nullptr; f = f->GetNext())
      if (f->GetUserData().pointer == static_cast<std::uintptr_t>(i) + 1) {
        m.ground->DestroyFixture(f);
        break;
      }
    o.pose = pose;
    add_obstacle_fixture(m.ground, o, i);
    return;
  }
}

std::vector<RayHit> World::ray_cast(Point2D a, Point2D b) const {
  std::vector<RayHit> hits;
  if (core::common::distance(a, b) <= 0.0) return hits;  // Box2D asserts on a zero-length ray
  AllHits callback(hits);
  impl_->world.RayCast(&callback, vec(a.x, a.y), vec(b.x, b.y));
  std::sort(hits.begin(), hits.end(), [](const RayHit& x, const RayHit& y) {
    return x.fraction < y.fraction || (x.fraction == y.fraction && x.obstacle < y.obstacle);
  });
  // Entering the overlap of two boxes of one wall (or of the four bounds) is one crossing: drop a hit
  // that enters the same wall as the hit kept before it, within that wall's thickness.
  const std::vector<Obstacle>& obs = impl_->obstacles;
  const auto same_wall = [&](const Obstacle& p, const Obstacle& q) {
    if (p.kind != q.kind) return false;
    if (p.kind == ObstacleKind::kBoundary) return true;
    return p.kind == ObstacleKind::kWall && p.source_index == q.source_index;
  };
  std::size_t kept = 0;
  for (std::size_t i = 0; i < hits.size(); ++i) {
    if (kept > 0) {
      const Obstacle& prev = obs[hits[kept - 1].obstacle];
      const Obstacle& cur = obs[hits[i].obstacle];
      if (same_wall(prev, cur) && core::common::distance(hits[kept - 1].point, hits[i].point) <= 2.0 * prev.half_y_m * 1.5) {
        continue;
      }
    }
    hits[kept++] = hits[i];
  }
  hits.resize(kept);
  return hits;
}

}  // namespace smartobj::sim::world
