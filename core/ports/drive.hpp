#pragma once
// Drive port: what the core commands of the base. Speeds are set points; the base applies its own
// acceleration limits, as a Pioneer's motor controller does.

namespace smartobj::core::ports {

class Drive {
 public:
  virtual ~Drive() = default;
  virtual void set_wheel_speeds(double left_mps, double right_mps) = 0;
};

}  // namespace smartobj::core::ports
