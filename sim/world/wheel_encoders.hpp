#pragma once
// Two quadrature wheel encoders and the conversion a robot's driver does with them. The encoders count
// the wheels' TRUE rotation (true travel / true radius), with a random error standing for slip and
// uneven floor; the driver turns ticks into metres with the NOMINAL radius and base, so a wrong radius
// or base in the robot's belief shows up as systematic odometry error, as on a real base.
#include <cstdint>

#include "core/common/rng.hpp"
#include "core/common/time.hpp"
#include "core/ports/odometry.hpp"
#include "sim/scenario/scenario.hpp"

namespace smartobj::sim::world {

struct WheelTicks {
  std::int64_t left = 0;
  std::int64_t right = 0;
};

class WheelEncoders {
 public:
  // Throws std::invalid_argument for a non-positive radius, base or tick count, or negative sigma.
  WheelEncoders(const scenario::Robot& robot, core::common::Rng rng);

  // Adds one step of true ground travel [m] of each wheel (signed). The random error of a wheel has a
  // variance sigma^2 * |travel|, so over a path it grows linearly with the distance the wheel rolled.
  // One normal is drawn per wheel per call whatever the travel, so the stream's use does not depend
  // on the motion (and two noise levels on one seed share their random numbers).
  void add_travel(double left_m, double right_m);

  WheelTicks ticks() const;
  // Odometry since the previous call (or construction), from tick deltas and the nominal geometry:
  // delta_distance = (dl + dr) / 2, delta_theta = (dr - dl) / nominal base.
  core::ports::OdometryIncrement take_odometry(core::common::Time now);

  // The encoders' view of each wheel's travel before quantisation [m of true-radius rolling].
  double measured_left_m() const { return measured_left_m_; }
  double measured_right_m() const { return measured_right_m_; }

 private:
  std::int64_t to_ticks(double travel_m, double true_radius_m) const;

  core::common::Rng rng_;
  double sigma_per_sqrt_m_;
  double true_left_radius_m_, true_right_radius_m_;
  double nominal_radius_m_, nominal_base_m_;
  double ticks_per_rev_;
  double measured_left_m_ = 0.0, measured_right_m_ = 0.0;
  WheelTicks last_taken_;
};

}  // namespace smartobj::sim::world
