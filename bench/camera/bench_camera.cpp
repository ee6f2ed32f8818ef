// Milliseconds per 640 x 480 camera frame in an office scene: sharp, and with 8 and
// 16 motion-blur sub-frames, split into GL rendering and the sensor stages.
// Usage: bench_camera [frames_per_case=60]
#include <time.h>

#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <string>

#include "bench/camera/office_scene.hpp"
#include "sim/camera/sensor_model.hpp"
#include "sim/camera/simulated_camera.hpp"

namespace {

using namespace smartobj::sim::camera;
using smartobj::core::common::Pose2D;
using smartobj::core::common::Time;
using Clock = std::chrono::steady_clock;

double ms_since(Clock::time_point t0) { return std::chrono::duration<double, std::milli>(Clock::now() - t0).count(); }
// CPU time of the whole process (all llvmpipe and OpenCV threads): on a machine shared with other
// work, wall time measures the neighbours; CPU time measures this code.
double cpu_ms() {
  timespec ts{};
  clock_gettime(CLOCK_PROCESS_CPUTIME_ID, &ts);
  return ts.tv_sec * 1e3 + ts.tv_nsec * 1e-6;
}

// A robot turning in place in the middle of the office at omega (rad/s), looking around the room.
PoseHistory turning(double omega) { return constant_twist_history({0.5, 0.0, 0.0}, Time::zero(), 0.0, omega); }

// The office with its painted walls and ceiling as flat colours (TextureSpec::colour): no sampling there.
Scene flat_paint_office() {
  Scene s = smartobj::bench::camera::office_scene();
  s.ceiling.texture = TextureSpec::colour({215, 222, 225});
  for (auto& w : s.walls)
    if (w.texture.builtin == "wall_paint") w.texture = TextureSpec::colour({210, 222, 225});
  return s;
}

// The office with the inner wall and the long south wall glass: blended panes drawn after the rest.
Scene glass_office() {
  Scene s = smartobj::bench::camera::office_scene();
  s.walls[0].glass = true;
  s.walls[4].glass = true;
  return s;
}

enum class Look { kTextured, kFlatPaint, kGlass };

void run_case(const char* label, int max_subframes, double omega, int frames, Look look = Look::kTextured) {
  const Scene scene = look == Look::kFlatPaint ? flat_paint_office()
                      : look == Look::kGlass   ? glass_office()
                                               : smartobj::bench::camera::office_scene();
  CameraConfig config;
  config.blur.max_subframes = max_subframes;
  config.exposure.mode = ExposurePolicy::Mode::kFixed;
  config.exposure.fixed_exposure_ms = 20.0;
  SimulatedCamera cam(scene, config, 1);
  const PoseHistory history = turning(omega);
  const Time period = Time::ms(67);
  for (int i = 0; i < 3; ++i) cam.capture(history, period * (i + 1));  // warm-up
  int subframes = 0;
  const auto t0 = Clock::now();
  const double c0 = cpu_ms();
  for (int i = 0; i < frames; ++i) subframes = cam.capture(history, period * (i + 10)).subframes;
  const double per_frame = ms_since(t0) / frames, cpu_per_frame = (cpu_ms() - c0) / frames;
  std::printf("%-28s subframes=%2d  wall %7.2f ms/frame  cpu %7.2f ms/frame\n", label, subframes, per_frame,
              cpu_per_frame);
}

// The stages on their own: GL render of one view, linear accumulation, develop (noise, gamma).
void run_stages(int frames) {
  const Scene scene = smartobj::bench::camera::office_scene();
  const CameraConfig config;
  SceneRenderer renderer(scene, intrinsics(config), config.near_m, config.far_m);
  SensorModel sensor(config.sensor);
  std::printf("GL renderer: %s\n", renderer.gl_renderer_name().c_str());
  const PoseHistory history = turning(1.0);
  double render_ms = 0, add_ms = 0, develop_ms = 0, render_cpu = 0, develop_cpu = 0;
  cv::Mat out;
  for (int i = 0; i < frames + 3; ++i) {
    const CameraPose3D pose = camera_pose(history(Time::ms(67) * i), config.mount);
    auto t0 = Clock::now();
    double c0 = cpu_ms();
    const cv::Mat& bgra = renderer.render(pose);
    const double r = ms_since(t0), rc = cpu_ms() - c0;
    t0 = Clock::now();
    sensor.begin(bgra.size(), 1);
    sensor.add(bgra);
    const double a = ms_since(t0);
    t0 = Clock::now();
    c0 = cpu_ms();
    sensor.develop(1.0, 1.0, static_cast<std::uint64_t>(i), out);
    const double d = ms_since(t0), dc = cpu_ms() - c0;
    if (i >= 3) render_ms += r, add_ms += a, develop_ms += d, render_cpu += rc, develop_cpu += dc;
  }
  std::printf("stages (wall): render %.2f ms, accumulate %.2f ms, develop (noise+gamma) %.2f ms per frame\n",
              render_ms / frames, add_ms / frames, develop_ms / frames);
  std::printf("stages (cpu):  render %.2f ms, develop %.2f ms per frame\n", render_cpu / frames, develop_cpu / frames);
}

}  // namespace

int main(int argc, char** argv) {
  const int frames = argc > 1 ? std::atoi(argv[1]) : 60;
  if (frames <= 0) {
    std::fprintf(stderr, "usage: bench_camera [frames_per_case > 0]\n");
    return 2;
  }
  const char* threads = std::getenv("LP_NUM_THREADS");
  std::printf("640x480, office scene (5 walls, 10 furniture, 20 objects, 3 lights), LP_NUM_THREADS=%s\n",
              threads ? threads : "(unset: llvmpipe uses one thread per core)");
  run_stages(frames);
  run_case("sharp (still robot)", 16, 0.0, frames);
  run_case("8 sub-frames (turning)", 8, 3.0, frames);
  run_case("16 sub-frames (turning)", 16, 3.0, frames);
  run_case("sharp, flat paint", 16, 0.0, frames, Look::kFlatPaint);
  run_case("8 sub-frames, flat paint", 8, 3.0, frames, Look::kFlatPaint);
  run_case("sharp, 2 glass walls", 16, 0.0, frames, Look::kGlass);
  run_case("8 sub-frames, 2 glass walls", 8, 3.0, frames, Look::kGlass);
  return 0;
}
