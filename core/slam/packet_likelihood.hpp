#pragma once
// One packet's likelihood at many places at once: the particle filter's particles and its likelihood grid's
// cells (the model is in ring_particle_filter.hpp). The geometry and the walls' test run over blocks of kBlock
// places in Eigen arrays (vectorised, set up once per packet); exp, log and log10 are libm's, one value at a
// time (glibc's run-time FMA versions are faster than Eigen's SSE2 ones). The last block is padded, and a
// place's value is the same whatever its index or the number of places asked for: a function of the place and
// the packet alone.
// The distance is sqrt(dx^2 + dy^2) (vectorised), not std::hypot: the two can differ in the last bit.
// Why: one place at a time, SLAM took 86-91 % of an exploration run's wall time, nearly all of it these
// likelihoods (bench/world, W2 in bench/README.md).
#include <cstddef>

#include <Eigen/Core>

#include "core/ranging/calibration_table.hpp"
#include "core/ranging/path_loss.hpp"
#include "core/ranging/wall_loss_model.hpp"
#include "core/slam/correlated_shadowing.hpp"
#include "core/slam/measurement_model.hpp"

namespace smartobj::core::slam {

// What a filter's likelihood depends on besides the packet; the pointers outlive the PacketLikelihood.
struct LikelihoodModel {
  MeasurementDomain domain = MeasurementDomain::kDb;
  const ranging::PathLossModel* path_loss = nullptr;
  const ranging::CalibrationTable* table = nullptr;  // range domain: the sigma at a place's distance
  const ranging::WallLossModel* walls = nullptr;
  double outlier_probability = 0.0;
  double floor_density = 0.0;  // the outlier floor's density
};

// A packet as the likelihood sees it.
struct PacketTerms {
  Eigen::Vector2d robot_xy = Eigen::Vector2d::Zero();
  Eigen::Matrix2d robot_xy_cov = Eigen::Matrix2d::Zero();
  double z = 0.0;       // the measurement in the domain (range m or dBm)
  double var_z = 0.0;   // its variance without pose uncertainty (dB domain; the range domain takes the table's)
  double rssi_dbm = 0.0;  // range domain with walls: the power the walls' loss is given back to
  double noise_variance_scale = 1.0;
};

class PacketLikelihood {
 public:
  static constexpr std::size_t kBlock = 64;
  static constexpr double kMinRhoM = 0.05;  // distances below this are taken as this

  PacketLikelihood(const LikelihoodModel& model, const PacketTerms& packet) : model_(model), packet_(packet) {}

  // Per place: e = measurement minus expected (walls included), var = its variance (the measurement's and the
  // robot position's), pose_var = the robot position's share of var. Any output may be null.
  void residuals(const double* xs, const double* ys, std::size_t n, double* e, double* var, double* pose_var) const;
  // The Gaussian with the outlier floor: log((1 - eps) N(e; 0, var) + floor).
  void log_likelihoods(const double* xs, const double* ys, std::size_t n, double* out) const;
  // Tracked shadowing: the likelihood given each place's shadowing mean mu[i] (already predicted to this
  // packet, with shared variance `shadow`), and mu[i]'s update by the packet's chance of being an inlier.
  // Outputs may not overlap the inputs or each other.
  void tracked_log_likelihoods(const double* xs, const double* ys, std::size_t n, const ShadowingVariance& shadow,
                               double* mu, double* out) const;

 private:
  using Block = Eigen::Array<double, static_cast<int>(kBlock), 1>;
  struct BlockResiduals {
    Block e, var, pose_var;
  };
  BlockResiduals block_residuals(const Block& x, const Block& y) const;
  // Calls f(first, count, x, y) per block: count real places from `first`, x and y padded with the last one.
  template <class F>
  static void for_each_block(const double* xs, const double* ys, std::size_t n, F&& f);

  LikelihoodModel model_;
  PacketTerms packet_;
};

}  // namespace smartobj::core::slam
