#pragma once
// The Camera port of the core, played by the simulator: while streaming, a frame's exposure ends every
// 1 / frame_rate_hz; at that instant (an event) the frame is handed to the core and its truth to the sim
// side, and rendered from the pose history if either asks for its pixels.
#include <functional>

#include "core/ports/camera.hpp"
#include "sim/camera/simulated_camera.hpp"
#include "sim/kernel/simulator.hpp"

namespace smartobj::sim::camera {

class CameraPort : public core::ports::Camera {
 public:
  using TruthSink = std::function<void(const CapturedFrame&)>;

  // `camera` and `sim` must outlive the port; `history` must answer for any time up to now().
  CameraPort(kernel::Simulator& sim, SimulatedCamera& camera, PoseHistory history);
  ~CameraPort() override;
  CameraPort(const CameraPort&) = delete;
  CameraPort& operator=(const CameraPort&) = delete;

  void set_frame_handler(std::function<void(const core::ports::CameraFrame&)> handler) override;
  // The first exposure ends one frame period after streaming starts.
  void set_streaming(bool on) override;
  // Sim side: every captured frame with its true camera pose (scoring, PNG/video dumps).
  void set_truth_sink(TruthSink sink) { truth_ = std::move(sink); }
  bool streaming() const { return streaming_; }
  // A camera outage (sim/faults): exposures keep their times, but no frame is rendered or delivered.
  void set_outage(bool out) { outage_ = out; }
  bool in_outage() const { return outage_; }

 private:
  void on_exposure_end();

  kernel::Simulator& sim_;
  SimulatedCamera& camera_;
  PoseHistory history_;
  std::function<void(const core::ports::CameraFrame&)> handler_;
  TruthSink truth_;
  kernel::PeriodicId periodic_{};
  bool streaming_ = false;
  bool outage_ = false;
};

}  // namespace smartobj::sim::camera
