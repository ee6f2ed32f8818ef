#include "sim/radio/wall_map.hpp"

#include <box2d/box2d.h>

#include <stdexcept>

namespace smartobj::sim::radio {

namespace {

// Box2D calls this once per fixture the ray intersects; returning 1 keeps the full ray, so every crossing
// is reported, in no particular order (the sum does not care).
class SumLossCallback : public b2RayCastCallback {
 public:
  explicit SumLossCallback(const std::vector<RadioWall>& walls) : walls_(walls) {}
  float ReportFixture(b2Fixture* fixture, const b2Vec2&, const b2Vec2&, float) override {
    loss_db += walls_[fixture->GetUserData().pointer].loss_db;
    ++crossings;
    return 1.0f;
  }
  double loss_db = 0.0;
  int crossings = 0;

 private:
  const std::vector<RadioWall>& walls_;
};

}  // namespace

WallMap::WallMap(std::vector<RadioWall> walls) : walls_(std::move(walls)), world_(std::make_unique<b2World>(b2Vec2(0, 0))) {
  b2BodyDef body_def;  // static by default
  b2Body* body = world_->CreateBody(&body_def);
  for (std::size_t i = 0; i < walls_.size(); ++i) {
    const auto& w = walls_[i];
    if (core::common::distance(w.a, w.b) < 1e-6)
      throw std::invalid_argument("radio wall " + std::to_string(i) + " has zero length");
    if (w.loss_db < 0) throw std::invalid_argument("radio wall " + std::to_string(i) + " has a negative loss_db");
    b2EdgeShape edge;
    edge.SetTwoSided(b2Vec2(static_cast<float>(w.a.x), static_cast<float>(w.a.y)),
                     b2Vec2(static_cast<float>(w.b.x), static_cast<float>(w.b.y)));
    b2FixtureDef fd;
    fd.shape = &edge;
    fd.userData.pointer = i;
    body->CreateFixture(&fd);
  }
}

WallMap::~WallMap() = default;

double WallMap::loss_db(Point2D from, Point2D to, int* crossings) const {
  SumLossCallback cb(walls_);
  const b2Vec2 p1(static_cast<float>(from.x), static_cast<float>(from.y));
  const b2Vec2 p2(static_cast<float>(to.x), static_cast<float>(to.y));
  // Box2D asserts on a zero-length ray.
  if (!walls_.empty() && b2DistanceSquared(p1, p2) > 1e-12f) world_->RayCast(&cb, p1, p2);
  if (crossings) *crossings = cb.crossings;
  return cb.loss_db;
}

}  // namespace smartobj::sim::radio
