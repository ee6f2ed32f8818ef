#include "core/robot/passage_probe.hpp"

#include <cmath>

namespace smartobj::core::robot {

using common::Point2D;

void PassageProbe::on_stall(const common::Pose2D& at, const GridPlanner& plan) {
  if (stalls_ == 0) {
    // Which side is nearer an obstacle: look a body half-width and a bit to either side.
    constexpr double kReachM = 0.3;
    const Point2D left{-std::sin(at.theta), std::cos(at.theta)};
    const double d_left = plan.obstacle_distance({at.x + kReachM * left.x, at.y + kReachM * left.y});
    const double d_right = plan.obstacle_distance({at.x - kReachM * left.x, at.y - kReachM * left.y});
    // A centred stall in a symmetric opening is a tie: left, whatever the last bits of the two distances say.
    constexpr double kTieM = 1e-9;
    across_ = d_left <= d_right + kTieM ? left : Point2D{-left.x, -left.y};
  }
  // A door leaves a centred robot about 0.4 m each side; the office's pose errors reach 0.5-0.9 m.
  static constexpr double kShiftsM[kShifts] = {0.25, -0.25, 0.45, -0.45};
  const double m = kShiftsM[stalls_ % kShifts];
  offset_ = {m * across_.x, m * across_.y};
  ++stalls_;
}

}  // namespace smartobj::core::robot
