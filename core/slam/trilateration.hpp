#pragma once
// Trilateration initialisation, the baseline the paper replaces (ICRA 2009 predecessor): collect ranges
// from eq. (1) until the robot has measured from three non-aligned positions, then solve for the mote by
// least squares over every range collected so far (linear solve, refined by Gauss-Newton with weights
// 1/sigma^2 from the calibration table). Its covariance is the Gauss-Newton (J^T W J)^-1.
// The facade accepts a fix only inside the environment bounds and otherwise retries with the next range.
// Why all ranges and not just three: three single RSSI ranges are hopeless at any realistic sigma_dB;
// using everything collected is the strongest honest version of the baseline.
#include <optional>
#include <vector>

#include <Eigen/Core>

#include "core/common/config_fields.hpp"

namespace smartobj::core::slam {

struct TrilaterationConfig {
  double min_baseline_m = 2.0;   // second position this far from the first; third this far off their line
  int gauss_newton_iterations = 8;

  static constexpr const char* kDefinedIn = "core/slam/trilateration.hpp";
  template <class Self, class V>
  static void fields(Self& c, V& v) {
    using config::Range;
    v.field(c.min_baseline_m, {"min_baseline_m", "m", Range::between(0.01, 100), "the three positions' least spacing and offset from a line"});
    v.field(c.gauss_newton_iterations, {"gauss_newton_iterations", "", Range::between(1, 100), "iterations of the least-squares fix"});
  }
};

struct TrilaterationResult {
  Eigen::Vector2d mean;
  Eigen::Matrix2d cov;
};

class TrilaterationInitialiser {
 public:
  explicit TrilaterationInitialiser(TrilaterationConfig config) : config_(config) {}

  void add(const Eigen::Vector2d& robot_xy, double range_m, double sigma_m);
  bool ready() const { return third_.has_value(); }
  // Least-squares fix; empty if not ready or the geometry is degenerate.
  std::optional<TrilaterationResult> solve() const;
  std::size_t count() const { return positions_.size(); }

 private:
  TrilaterationConfig config_;
  std::vector<Eigen::Vector2d> positions_;
  std::vector<double> ranges_;
  std::vector<double> sigmas_;
  std::optional<Eigen::Vector2d> first_, second_, third_;
};

// Weighted nonlinear least squares from an initial guess (exposed for tests).
std::optional<TrilaterationResult> solve_ranges(const std::vector<Eigen::Vector2d>& positions,
                                                const std::vector<double>& ranges,
                                                const std::vector<double>& sigmas, int iterations);

}  // namespace smartobj::core::slam
