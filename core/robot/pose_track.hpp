#pragma once
// The robot's recent pose estimates by time, so a camera frame can be placed where the robot believed it
// was at mid-exposure (frames arrive after their exposure; the robot has moved on since).
#include <deque>

#include "core/common/pose2d.hpp"
#include "core/common/time.hpp"

namespace smartobj::core::robot {

class PoseTrack {
 public:
  explicit PoseTrack(common::Time keep = common::Time::s(3)) : keep_(keep) {}

  void push(common::Time t, const common::Pose2D& pose) {
    samples_.push_back({t, pose});
    while (samples_.size() > 2 && samples_.front().time < t - keep_) samples_.pop_front();
  }
  bool empty() const { return samples_.empty(); }

  // Linear interpolation (heading along the short way); clamps outside the kept span.
  common::Pose2D at(common::Time t) const {
    if (samples_.empty()) return {};
    if (t <= samples_.front().time) return samples_.front().pose;
    if (t >= samples_.back().time) return samples_.back().pose;
    for (std::size_t i = 1; i < samples_.size(); ++i) {
      const Sample& b = samples_[i];
      if (b.time < t) continue;
      const Sample& a = samples_[i - 1];
      const double span = (b.time - a.time).seconds();
      const double f = span > 0 ? (t - a.time).seconds() / span : 1.0;
      return {a.pose.x + f * (b.pose.x - a.pose.x), a.pose.y + f * (b.pose.y - a.pose.y),
              common::wrap_angle(a.pose.theta + f * common::wrap_angle(b.pose.theta - a.pose.theta))};
    }
    return samples_.back().pose;
  }

  // Mean yaw rate over [from, to] (rad/s), for the blur a turn puts into a frame.
  double yaw_rate(common::Time from, common::Time to) const {
    const double dt = (to - from).seconds();
    if (dt <= 0) return 0.0;
    return common::wrap_angle(at(to).theta - at(from).theta) / dt;
  }

 private:
  struct Sample {
    common::Time time;
    common::Pose2D pose;
  };
  common::Time keep_;
  std::deque<Sample> samples_;
};

}  // namespace smartobj::core::robot
