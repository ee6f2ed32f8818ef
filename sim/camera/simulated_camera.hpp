#pragma once
// A camera in the simulated world: renders frames with motion blur from the robot's pose history,
// runs them through the sensor model and hands back the port frame plus the truth for scoring.
#include <cstdint>
#include <functional>

#include "core/common/pose2d.hpp"
#include "core/common/time.hpp"
#include "core/ports/camera.hpp"
#include "sim/camera/camera_config.hpp"
#include "sim/camera/camera_pose.hpp"
#include "sim/camera/distortion.hpp"
#include "sim/camera/scene.hpp"
#include "sim/camera/scene_renderer.hpp"
#include "sim/camera/sensor_model.hpp"
#include "sim/kernel/cost_meter.hpp"

namespace smartobj::sim::camera {

// The robot's true pose at any time inside an exposure window (the world's pose history).
using PoseHistory = std::function<core::common::Pose2D(core::common::Time)>;

struct CapturedFrame {
  core::ports::CameraFrame frame;  // what the core gets
  CameraPose3D camera_pose_end;    // truth at the frame's time stamp (exposure end)
  CameraPose3D camera_pose_mid;    // truth at mid-exposure, the pose a blurred frame is centred on
  int subframes = 1;
  double expected_motion_px = 0.0;
};

class SimulatedCamera {
 public:
  // noise_seed: e.g. RandomStreams::stream("camera").next_u64(); frame noise is a function of
  // (noise_seed, exposure end time) only.
  SimulatedCamera(const Scene& scene, const CameraConfig& config, std::uint64_t noise_seed);

  // Exposure and gain the policy picks for this scene's brightness.
  Exposure exposure() const;
  // Renders the frame whose exposure ends at `exposure_end`; call it at that time (causal).
  CapturedFrame capture(const PoseHistory& history, core::common::Time exposure_end, const Exposure& exposure);
  // The same frame with its pixels rendered when first asked for (CameraFrame::pixels()), which must be
  // before the world moves on: `history` must still answer for the exposure.
  CapturedFrame capture_on_demand(const PoseHistory& history, core::common::Time exposure_end, const Exposure& exposure);
  CapturedFrame capture_on_demand(const PoseHistory& history, core::common::Time exposure_end) {
    return capture_on_demand(history, exposure_end, exposure());
  }
  CapturedFrame capture(const PoseHistory& history, core::common::Time exposure_end) {
    return capture(history, exposure_end, exposure());
  }

  // Image motion expected over [start, end] (rotation f*dtheta plus translation parallax at
  // blur.parallax_depth_m), and the number of sub-frames that resolves it.
  double expected_motion_px(const PoseHistory& history, core::common::Time start, core::common::Time end) const;
  int subframes_for(double motion_px) const;

  // Rendering and the sensor model are charged to `costs` (the run's cost breakdown); null: not measured.
  void set_cost_meter(kernel::CostMeter* costs) { costs_ = costs; }
  std::uint64_t frames_rendered() const { return frames_rendered_; }  // developed frames
  std::uint64_t subframes_rendered() const { return subframes_rendered_; }

  SceneRenderer& renderer() { return renderer_; }
  const CameraConfig& config() const { return config_; }
  const core::ports::CameraIntrinsics& intrinsics() const { return k_; }

 private:
  cv::Mat develop(const PoseHistory& history, core::common::Time start, const Exposure& exposure, int subframes);

  CameraConfig config_;
  core::ports::CameraIntrinsics k_;
  DistortionRemap distortion_;
  SceneRenderer renderer_;
  SensorModel sensor_;
  std::uint64_t noise_seed_;
  cv::Mat distorted_acc_;
  kernel::CostMeter* costs_ = nullptr;
  std::uint64_t frames_rendered_ = 0;
  std::uint64_t subframes_rendered_ = 0;
};

// History of a robot moving with constant (v, omega) that is at `pose` at time `at`.
PoseHistory constant_twist_history(const core::common::Pose2D& pose, core::common::Time at, double v, double omega);

// One frame, for `smartobj render`: the robot is at `pose` at mid-exposure, moving with (v, omega).
// exposure_ms <= 0 lets the exposure policy choose (then gain too); otherwise gain is the policy's
// fixed_gain when the policy is kFixed, else 1.
CapturedFrame render_one_shot(const Scene& scene, const CameraConfig& config, const core::common::Pose2D& pose,
                              double v = 0.0, double omega = 0.0, double exposure_ms = 0.0,
                              std::uint64_t noise_seed = 0);

}  // namespace smartobj::sim::camera
