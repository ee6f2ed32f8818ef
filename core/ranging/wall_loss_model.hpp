#pragma once
// The robot's knowledge of what walls do to a packet: each wall of its floor plan with a penetration loss
// (dB at 2.4 GHz: drywall ~3-5, concrete 10-15), and the total loss on the straight line between two
// points. Added to eq. (1) it gives the wall-aware expected power of a link,
//   h(r, m) = A - 10 n_p log10(|m - r| / d0) - sum of the losses of the walls the segment r -> m crosses,
// which the particle filter evaluates per particle and the EKF at its estimates (PAPER.md's model is the
// free-space case: no walls).
//
// Why: in the office the unmodelled walls are a position-dependent bias of up to ~16 dB, larger than the
// shadowing the filter is told of; it dominated both the initialisers and the EKF (bench/slam).
// Why the Jacobian ignores the walls: the loss is piecewise constant in r and m, so its derivative is zero
// almost everywhere; the EKF's linearisation is the free-space one plus a known offset.
// Cost: O(walls) per evaluation; a floor plan has tens of walls, a particle update a thousand particles, so
// the filters ask for all of a packet's places at once (loss_db over arrays: the walls' terms are set once
// per packet and the test is branch-free over the places).
#include <cstddef>
#include <vector>

#include <Eigen/Core>

namespace smartobj::core::ranging {

struct AttenuatingWall {
  Eigen::Vector2d a = Eigen::Vector2d::Zero();
  Eigen::Vector2d b = Eigen::Vector2d::Zero();
  double loss_db = 0.0;
};

class WallLossModel {
 public:
  WallLossModel() = default;  // no walls: the paper's free-space model
  // Zero-length walls and negative or non-finite losses: std::invalid_argument naming the wall's index.
  explicit WallLossModel(std::vector<AttenuatingWall> walls);

  // Sum of loss_db over the walls the segment from -> to crosses. A segment that only touches a wall at
  // an end point, or runs along it, does not cross it (a mote standing against a wall is not behind it).
  double loss_db(const Eigen::Vector2d& from, const Eigen::Vector2d& to) const;
  // The same from one point to n points (xs[i], ys[i]), into out[i]: the same test and the same sums, so
  // out[i] equals loss_db(from, {xs[i], ys[i]}) to the bit. out must not overlap xs or ys.
  void loss_db(const Eigen::Vector2d& from, const double* xs, const double* ys, std::size_t n, double* out) const;

  bool empty() const { return walls_.empty(); }
  const std::vector<AttenuatingWall>& walls() const { return walls_; }

 private:
  std::vector<AttenuatingWall> walls_;
};

}  // namespace smartobj::core::ranging
