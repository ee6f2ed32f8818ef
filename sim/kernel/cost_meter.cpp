#include "sim/kernel/cost_meter.hpp"

#include <ctime>
#include <stdexcept>

namespace smartobj::sim::kernel {

namespace {

double thread_cpu_s() {
  timespec ts{};
  clock_gettime(CLOCK_THREAD_CPUTIME_ID, &ts);
  return static_cast<double>(ts.tv_sec) + 1e-9 * static_cast<double>(ts.tv_nsec);
}

Cost cost_of(core::common::CoreWork w) {
  switch (w) {
    case core::common::CoreWork::kSlam: return Cost::kSlam;
    case core::common::CoreWork::kFeatureExtraction: return Cost::kFeatureExtraction;
    case core::common::CoreWork::kMatching: return Cost::kMatching;
    case core::common::CoreWork::kFloorCompass: return Cost::kFloorCompass;
  }
  return Cost::kOther;
}

}  // namespace

std::string_view to_string(Cost c) {
  switch (c) {
    case Cost::kOther: return "other";
    case Cost::kPhysics: return "physics";
    case Cost::kRadio: return "radio";
    case Cost::kSlam: return "slam";
    case Cost::kRendering: return "rendering";
    case Cost::kSensorModel: return "sensor_model";
    case Cost::kFeatureExtraction: return "feature_extraction";
    case Cost::kMatching: return "matching";
    case Cost::kFloorCompass: return "floor_compass";
    case Cost::kMissionLogic: return "mission_logic";
    case Cost::kOutput: return "output";
    case Cost::kCount: break;
  }
  return "?";
}

void CostMeter::start() {
  *this = CostMeter();
  started_cpu_s_ = window_cpu_start_s_ = thread_cpu_s();
  started_ = last_ = window_start_ = Clock::now();
  stack_[0] = Cost::kOther;
  depth_ = 1;
}

void CostMeter::stop() {
  if (depth_ != 1) throw std::logic_error("CostMeter::stop: a component was entered and not left");
  const Clock::time_point now = Clock::now();
  charge(now);
  close_cpu_window(now);
  total_cpu_s_ = window_cpu_start_s_ - started_cpu_s_;
  stopped_ = now;
  depth_ = 0;
}

void CostMeter::enter(Cost c) {
  if (depth_ == 0) return;
  if (depth_ == kMaxDepth) throw std::logic_error("CostMeter::enter: components nested too deep");
  charge(Clock::now());
  stack_[depth_++] = c;
}

void CostMeter::leave() {
  if (depth_ == 0) return;
  if (depth_ == 1) throw std::logic_error("CostMeter::leave: no component to leave");
  charge(Clock::now());
  --depth_;
}

void CostMeter::begin(core::common::CoreWork work) { enter(cost_of(work)); }
void CostMeter::end(core::common::CoreWork) { leave(); }

void CostMeter::charge(Clock::time_point now) {
  const Clock::duration d = now - last_;
  const std::size_t top = index(stack_[depth_ - 1]);
  wall_[top] += d;
  window_wall_[top] += d;
  last_ = now;
  if (now - window_start_ >= kCpuWindow) close_cpu_window(now);
}

void CostMeter::close_cpu_window(Clock::time_point now) {
  const double cpu = thread_cpu_s();
  const double spent = cpu - window_cpu_start_s_;
  const double window = std::chrono::duration<double>(now - window_start_).count();
  for (std::size_t i = 0; i < kCostCount; ++i) {
    if (window > 0.0) cpu_s_[i] += spent * std::chrono::duration<double>(window_wall_[i]).count() / window;
    window_wall_[i] = Clock::duration::zero();
  }
  window_cpu_start_s_ = cpu;
  window_start_ = now;
}

}  // namespace smartobj::sim::kernel
