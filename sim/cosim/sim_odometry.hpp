#pragma once
// The Odometry port: samples the world's encoders at the scenario's odometry rate, as a base's
// firmware would, and hands each increment to the core.
#include "core/ports/odometry.hpp"
#include "sim/kernel/simulator.hpp"
#include "sim/world/world.hpp"

namespace smartobj::sim::cosim {

class SimOdometry final : public core::ports::Odometry {
 public:
  SimOdometry(kernel::Simulator& sim, world::World& world, core::common::Time period, core::common::Time first)
      : world_(world) {
    sim.schedule_periodic(first, period, [this, &sim] {
      const core::ports::OdometryIncrement inc = world_.take_odometry(sim.now());
      if (handler_) handler_(inc);
    });
  }
  void set_handler(std::function<void(const core::ports::OdometryIncrement&)> handler) override {
    handler_ = std::move(handler);
  }

 private:
  world::World& world_;
  std::function<void(const core::ports::OdometryIncrement&)> handler_;
};

}  // namespace smartobj::sim::cosim
