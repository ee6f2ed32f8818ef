#include "sim/camera/camera_port.hpp"

namespace smartobj::sim::camera {

CameraPort::CameraPort(kernel::Simulator& sim, SimulatedCamera& camera, PoseHistory history)
    : sim_(sim), camera_(camera), history_(std::move(history)) {}

CameraPort::~CameraPort() {
  if (streaming_) sim_.cancel_periodic(periodic_);
}

void CameraPort::set_frame_handler(std::function<void(const core::ports::CameraFrame&)> handler) {
  handler_ = std::move(handler);
}

void CameraPort::set_streaming(bool on) {
  if (on == streaming_) return;
  streaming_ = on;
  if (!on) {
    sim_.cancel_periodic(periodic_);
    return;
  }
  const core::common::Time period = core::common::Time::from_seconds(1.0 / camera_.config().frame_rate_hz);
  periodic_ = sim_.schedule_periodic(sim_.now() + period, period, [this] { on_exposure_end(); });
}

void CameraPort::on_exposure_end() {
  if (outage_) return;
  // Rendered now, at the end of its exposure, from poses the world has already recorded (causal), and only
  // if the truth sink or the core asks for its pixels.
  const CapturedFrame f = camera_.capture_on_demand(history_, sim_.now());
  if (truth_) {
    const kernel::CostMeter::Scope scope(sim_.cost_meter(), kernel::Cost::kOutput);
    truth_(f);
  }
  if (handler_) {
    const kernel::CostMeter::Scope scope(sim_.cost_meter(), kernel::Cost::kMissionLogic);
    handler_(f.frame);
  }
}

}  // namespace smartobj::sim::camera
