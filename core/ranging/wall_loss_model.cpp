#include "core/ranging/wall_loss_model.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>

namespace smartobj::core::ranging {
namespace {

double cross(double ux, double uy, double vx, double vy) { return ux * vy - uy * vx; }

// The segment from -> to crosses wall a -> b properly (touching or running along it is not crossing) when
// `from` and `to` lie strictly on opposite sides of the wall's line and a and b strictly on opposite sides of
// the segment's line: two products of cross products, each negative. No division, so the same arithmetic for
// one point and for arrays.
struct WallTerms {
  double ax, ay, wx, wy;  // a, and b - a
  double side_from;       // cross(from - a, b - a): which side of the wall's line `from` is on (0: on it)
  double a_from_x, a_from_y, b_from_x, b_from_y;  // a - from, b - from
};

WallTerms terms(const AttenuatingWall& w, const Eigen::Vector2d& from) {
  WallTerms t{};
  t.ax = w.a.x();
  t.ay = w.a.y();
  t.wx = w.b.x() - w.a.x();
  t.wy = w.b.y() - w.a.y();
  t.side_from = cross(from.x() - t.ax, from.y() - t.ay, t.wx, t.wy);
  t.a_from_x = w.a.x() - from.x();
  t.a_from_y = w.a.y() - from.y();
  t.b_from_x = w.b.x() - from.x();
  t.b_from_y = w.b.y() - from.y();
  return t;
}

// Negative: the segment crosses the wall (both products negative). As one max, so the loop has no branch and
// vectorises. Points on a line are decided by the rounding of the products, as any test does; a NaN product is
// ignored by max (non-finite coordinates are refused before they get here).
double crossing_margin(const WallTerms& t, double fx, double fy, double x, double y) {
  const double side_to = cross(x - t.ax, y - t.ay, t.wx, t.wy);
  const double rx = x - fx, ry = y - fy;
  return std::max(side_to * t.side_from, cross(t.a_from_x, t.a_from_y, rx, ry) * cross(t.b_from_x, t.b_from_y, rx, ry));
}

void add_crossings(const WallTerms& t, double loss, double fx, double fy, const double* __restrict xs,
                   const double* __restrict ys, std::size_t n, double* __restrict out) {
  for (std::size_t i = 0; i < n; ++i) out[i] += crossing_margin(t, fx, fy, xs[i], ys[i]) < 0.0 ? loss : 0.0;
}

}  // namespace

WallLossModel::WallLossModel(std::vector<AttenuatingWall> walls) : walls_(std::move(walls)) {
  for (std::size_t i = 0; i < walls_.size(); ++i) {
    const auto& w = walls_[i];
    if (!w.a.allFinite() || !w.b.allFinite() || (w.b - w.a).squaredNorm() == 0.0)
      throw std::invalid_argument("wall loss model: wall " + std::to_string(i) + " has zero length or a non-finite end");
    if (!std::isfinite(w.loss_db) || w.loss_db < 0.0)
      throw std::invalid_argument("wall loss model: wall " + std::to_string(i) + " has loss " +
                                  std::to_string(w.loss_db) + " dB (expected a finite value >= 0)");
  }
}

double WallLossModel::loss_db(const Eigen::Vector2d& from, const Eigen::Vector2d& to) const {
  double loss = 0.0;
  loss_db(from, &to.x(), &to.y(), 1, &loss);
  return loss;
}

void WallLossModel::loss_db(const Eigen::Vector2d& from, const double* xs, const double* ys, std::size_t n,
                            double* out) const {
  for (std::size_t i = 0; i < n; ++i) out[i] = 0.0;
  for (const auto& w : walls_) {
    const WallTerms t = terms(w, from);
    if (t.side_from == 0.0) continue;  // `from` on the wall's line: no segment from it crosses the wall
    add_crossings(t, w.loss_db, from.x(), from.y(), xs, ys, n, out);
  }
}

}  // namespace smartobj::core::ranging
