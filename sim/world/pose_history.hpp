#pragma once
// A fixed-capacity ring buffer of (time, true pose), one sample per physics step. The camera renders a
// frame at the end of its exposure from the poses inside the exposure window (motion blur, DESIGN.md).
#include <cstddef>
#include <vector>

#include "core/common/pose2d.hpp"
#include "core/common/time.hpp"

namespace smartobj::sim::world {

using core::common::Pose2D;
using core::common::Time;

struct PoseSample {
  Time time;
  Pose2D pose;
};

class PoseHistory {
 public:
  // Keeps the newest `capacity` samples (at least 2); allocates once, here.
  explicit PoseHistory(std::size_t capacity);

  // Times must not decrease; a sample at the newest time replaces it. Throws std::invalid_argument
  // for a time older than the newest (a bug in the caller).
  void push(Time t, const Pose2D& pose);

  // The pose at t by linear interpolation between the two samples around it, the heading along the
  // short arc. Outside the buffer it CLAMPS: before the oldest sample it returns the oldest pose, after
  // the newest the newest (no extrapolation). Use covers() to tell. Throws std::logic_error if empty.
  Pose2D pose_at(Time t) const;
  bool covers(Time t) const { return size_ > 0 && t >= oldest().time && t <= newest().time; }

  bool empty() const { return size_ == 0; }
  std::size_t size() const { return size_; }
  std::size_t capacity() const { return buffer_.size(); }
  const PoseSample& oldest() const { return at(0); }
  const PoseSample& newest() const { return at(size_ - 1); }
  // i-th sample from the oldest (0 <= i < size()).
  const PoseSample& at(std::size_t i) const { return buffer_[(head_ + i) % buffer_.size()]; }

 private:
  std::vector<PoseSample> buffer_;
  std::size_t head_ = 0;  // index of the oldest sample
  std::size_t size_ = 0;
};

// Interpolates a -> b at fraction alpha in [0, 1], the heading along the short arc, wrapped.
Pose2D interpolate(const Pose2D& a, const Pose2D& b, double alpha);

}  // namespace smartobj::sim::world
