#include "sim/world/pose_history.hpp"

#include <algorithm>
#include <stdexcept>

namespace smartobj::sim::world {

using core::common::wrap_angle;

PoseHistory::PoseHistory(std::size_t capacity) : buffer_(std::max<std::size_t>(capacity, 2)) {}

void PoseHistory::push(Time t, const Pose2D& pose) {
  if (size_ > 0) {
    PoseSample& last = buffer_[(head_ + size_ - 1) % buffer_.size()];
    if (t < last.time) throw std::invalid_argument("PoseHistory::push: time goes backwards");
    if (t == last.time) {
      last.pose = pose;
      return;
    }
  }
  if (size_ < buffer_.size()) {
    buffer_[(head_ + size_) % buffer_.size()] = {t, pose};
    ++size_;
  } else {
    buffer_[head_] = {t, pose};  // overwrite the oldest
    head_ = (head_ + 1) % buffer_.size();
  }
}

Pose2D interpolate(const Pose2D& a, const Pose2D& b, double alpha) {
  return {a.x + alpha * (b.x - a.x), a.y + alpha * (b.y - a.y),
          wrap_angle(a.theta + alpha * wrap_angle(b.theta - a.theta))};
}

Pose2D PoseHistory::pose_at(Time t) const {
  if (size_ == 0) throw std::logic_error("PoseHistory::pose_at: no sample recorded yet");
  if (t <= oldest().time) return oldest().pose;
  if (t >= newest().time) return newest().pose;
  // Binary search for the first sample later than t; steps may vary, so no index arithmetic on time.
  std::size_t lo = 0, hi = size_ - 1;  // at(lo).time < t < at(hi).time
  while (hi - lo > 1) {
    const std::size_t mid = lo + (hi - lo) / 2;
    if (at(mid).time <= t) lo = mid; else hi = mid;
  }
  const PoseSample& a = at(lo);
  const PoseSample& b = at(hi);
  const double alpha = static_cast<double>((t - a.time).count_ns()) / static_cast<double>((b.time - a.time).count_ns());
  return interpolate(a.pose, b.pose, alpha);
}

}  // namespace smartobj::sim::world
