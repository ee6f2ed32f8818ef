#pragma once
// The Odometry port as the co-simulator hosts it: publish(now), called at the odometry rate, takes the
// encoder increment since the previous call from the world and hands it to the core's handler.
#include <functional>
#include <utility>

#include "core/ports/odometry.hpp"
#include "sim/world/world.hpp"

namespace smartobj::sim::world {

class OdometryPort final : public core::ports::Odometry {
 public:
  explicit OdometryPort(World& world) : world_(world) {}

  void set_handler(std::function<void(const core::ports::OdometryIncrement&)> handler) override {
    handler_ = std::move(handler);
  }
  // Without a handler the increment is still taken, so a late subscriber does not get a jump.
  void publish(Time now) {
    const core::ports::OdometryIncrement inc = world_.take_odometry(now);
    if (handler_) handler_(inc);
  }

 private:
  World& world_;
  std::function<void(const core::ports::OdometryIncrement&)> handler_;
};

}  // namespace smartobj::sim::world
