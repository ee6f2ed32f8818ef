#pragma once
// Frames rendered by sim/camera (OSMesa): textured boxes of the smart-object types from sim/textures,
// their look-alikes as dummies, reference views from ReferenceViewRenderer rings, and test frames
// from SimulatedCamera with the robot turning during the exposure (real motion blur from the pose
// history) and dim light (scene brightness 0.3: the sensor model adds the noise).
#include <cstdint>
#include <vector>

#include "bench/recognition/frame_source.hpp"
#include "sim/camera/camera_config.hpp"
#include "sim/camera/scene.hpp"

namespace smartobj::bench::recognition {

struct RenderedConfig {
  std::uint64_t seed = 1;
  int objects = 4;
  double exposure_ms = 20.0;
  std::vector<double> view_distance_m = {1, 3, 5};
  double view_step_deg = 30.0;
};

class RenderedFrameSource final : public FrameSource {
 public:
  explicit RenderedFrameSource(RenderedConfig params);
  const std::vector<ObjectModel>& objects() const override { return objects_; }
  TestFrame frame(int index, double blur_px) const override;

 private:
  RenderedConfig params_;
  sim::camera::CameraConfig config_;
  std::vector<sim::camera::Solid> smart_, dummies_;
  std::vector<ObjectModel> objects_;
};

}  // namespace smartobj::bench::recognition
