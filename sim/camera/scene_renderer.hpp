#pragma once
// Headless rasteriser of a Scene: one OSMesa (software OpenGL, no display) context per instance, made
// at construction with every texture uploaded once and every solid compiled into a display list, then
// reused frame after frame. Not thread-safe; one instance per simulation (per thread).
#include <cstddef>
#include <memory>
#include <string>

#include <opencv2/core/mat.hpp>

#include "core/common/pose2d.hpp"
#include "core/ports/camera.hpp"
#include "sim/camera/camera_pose.hpp"
#include "sim/camera/scene.hpp"

namespace smartobj::sim::camera {

class SceneRenderer {
 public:
  // `k` gives the resolution and the ideal pinhole projection to render with. Throws std::runtime_error
  // if OSMesa cannot create a context, sim::textures::TextureError for a bad texture, and
  // std::invalid_argument for a malformed scene.
  SceneRenderer(const Scene& scene, const core::ports::CameraIntrinsics& k, double near_m, double far_m);
  ~SceneRenderer();
  SceneRenderer(const SceneRenderer&) = delete;
  SceneRenderer& operator=(const SceneRenderer&) = delete;

  // Renders the view from `pose`; the result is BGRA CV_8UC4, top row first, and stays valid until the
  // next call (it is the context's own colour buffer: no copy, no allocation). A jitter shifts the image
  // by a fraction of a pixel (the sub-frames of a blurred frame use it to anti-alias their mean).
  const cv::Mat& render(const CameraPose3D& pose, double jitter_x_px = 0.0, double jitter_y_px = 0.0);

  // Another pinhole projection of the same resolution (a zoomed or shifted crop of a finer sensor, as the
  // reference views of small objects use); throws std::invalid_argument for another resolution.
  void set_intrinsics(const core::ports::CameraIntrinsics& k);

  // Point-sampled minification (nearest texel of the nearest mip level, ~9 % cheaper): for the
  // sub-frames of a blurred frame, whose mean hides the sampling pattern. Magnification stays bilinear.
  void set_fast_sampling(bool on);

  // Objects may be moved between frames (e.g. pushed by the robot); index into Scene::objects.
  void set_object_pose(std::size_t index, const core::common::Pose2D& pose);
  std::size_t object_count() const;
  double brightness() const;

  // Which OpenGL implementation renders ("llvmpipe (LLVM 15.0.6, 256 bits)", "softpipe", ...).
  std::string gl_renderer_name() const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace smartobj::sim::camera
