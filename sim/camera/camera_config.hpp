#pragma once
// What a camera *is*: optics, mount, timing, sensor and exposure policy. Plain structs with sane defaults
// (the paper's robot camera: 640 x 480, 90 degree horizontal field of view).
#include <cstdint>

#include "core/common/config_fields.hpp"
#include "core/common/pose2d.hpp"
#include "core/common/time.hpp"
#include "core/ports/camera.hpp"

namespace smartobj::sim::camera {

// Where the camera sits on the robot, in the robot's frame (x forward, y left, z up from the floor).
struct MountPose {
  double x = 0.10, y = 0.0, height = 0.30;  // metres
  double pitch = 0.0;                        // radians; positive tilts the optical axis up
  double yaw = 0.0;                          // radians; relative to the robot's heading
};

struct SensorConfig {
  double full_well_e = 10000.0;  // electrons at white, gain 1: sets the shot-noise level
  double read_noise_e = 5.0;     // electrons rms
  double gamma = 2.2;            // output encoding; rendered textures are taken as gamma-encoded
  // Exposure at which a scene of brightness 1 renders at its nominal level with gain 1.
  double reference_exposure_ms = 8.0;
  bool noise = true;             // off only for geometry tests
};

// The exposure times a scenario and `render --exposure-ms` accept: a frame's, not a time-lapse's.
inline constexpr core::config::Range kExposureRangeMs = core::config::Range::between(0.01, 1000.0);

// Trades exposure time (motion blur) against gain (noise) when the light is dim.
struct ExposurePolicy {
  enum class Mode { kFixed, kAuto };
  Mode mode = Mode::kAuto;
  double fixed_exposure_ms = 8.0;  // kFixed
  double fixed_gain = 1.0;         // kFixed
  double max_exposure_ms = 20.0;   // kAuto: longest exposure before gain is raised instead
  double min_exposure_ms = 0.1;
  double max_gain = 16.0;          // kAuto: beyond this the frame comes out dark
};

struct MotionBlurConfig {
  int max_subframes = 16;
  double max_px_per_subframe = 1.0;  // target image motion between consecutive sub-frames
  double parallax_depth_m = 1.0;     // nearest depth assumed when turning translation into pixel motion
  // From this many sub-frames on, textures are point-sampled when minified: the mean of the sub-frames
  // hides the pattern, and each sub-frame is ~9 % cheaper. 0 disables.
  int fast_sampling_from = 4;
};

struct CameraConfig {
  int width = 640, height = 480;
  double hfov_deg = 90.0;
  double k1 = 0.0, k2 = 0.0;  // radial distortion (OpenCV model), applied as a remap of the ideal image
  MountPose mount;
  double frame_rate_hz = 4.0;  // what the robot can describe: a MoBIF extraction takes about 70 ms
  ExposurePolicy exposure;
  SensorConfig sensor;
  MotionBlurConfig blur;
  double near_m = 0.05, far_m = 50.0;
};

// Pinhole intrinsics of the delivered (distorted) image: square pixels, principal point at the image
// centre in OpenCV's convention (pixel centres at integer coordinates).
core::ports::CameraIntrinsics intrinsics(const CameraConfig& config);

struct Exposure {
  core::common::Time duration;
  double gain = 1.0;
};
// The exposure the policy picks for a scene of the given brightness (1 = normally lit office).
Exposure choose_exposure(const CameraConfig& config, double scene_brightness);

// Throws std::invalid_argument naming the field if a value is out of range.
void validate(const CameraConfig& config);

}  // namespace smartobj::sim::camera
