#pragma once
// The axis-aligned box the motes are known to be in (the environment's extent, from the scenario or the
// operator). It is the support of the particle filter's uniform prior and of its recovery particles.
namespace smartobj::core::slam {

struct EnvironmentBounds {
  double min_x = 0.0;
  double min_y = 0.0;
  double max_x = 20.0;
  double max_y = 20.0;

  bool contains(double x, double y) const { return x >= min_x && x <= max_x && y >= min_y && y <= max_y; }
  double area() const { return (max_x - min_x) * (max_y - min_y); }
  double width() const { return max_x - min_x; }
  double height() const { return max_y - min_y; }
};

}  // namespace smartobj::core::slam
