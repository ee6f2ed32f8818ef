#pragma once
// A hand-driven world for the robot's core (Explorer, Mission) without the simulator: a kinematic base
// behind the Drive and Odometry ports, an air of scripted motes behind the robot's Radio, a camera whose
// frames a test chooses, all on the FakeTimer of tests/core/mote/fake_ports.hpp. And the one place the tests
// listen to the core (Recorder): when the listener setters change, only it changes.
#include <algorithm>
#include <cmath>
#include <cstdint>
#include <functional>
#include <limits>
#include <optional>
#include <string>
#include <utility>
#include <variant>
#include <vector>

#include <opencv2/core.hpp>

#include "core/common/pose2d.hpp"
#include "core/ports/camera.hpp"
#include "core/ports/drive.hpp"
#include "core/ports/odometry.hpp"
#include "core/ports/radio.hpp"
#include "core/protocol/fragmenter.hpp"
#include "core/protocol/messages.hpp"
#include "core/ranging/path_loss.hpp"
#include "core/robot/explorer.hpp"
#include "core/robot/mission.hpp"
#include "tests/core/mote/fake_ports.hpp"

namespace smartobj::testing {

using core::common::Point2D;
using core::common::Pose2D;

// A differential-drive base integrated kinematically every `step`: the wheels run at the commanded speeds
// (times their scale: 1 is a perfect base), and the odometry reports what the wheels did, read through the
// robot's nominal wheel radius (odometry_scale: 1 is a perfect base). Where `blocked` says the next pose is inside something, the base stays put and its wheels
// do not turn (the stall a real base pressed against a wall shows).
class FakeBase final : public core::ports::Drive, public core::ports::Odometry {
 public:
  struct Config {
    Pose2D start;
    Time step = Time::ms(10);
    double wheel_base_m = 0.33;  // true, and nominal unless told otherwise
    double left_scale = 1.0, right_scale = 1.0;
    // Reported / true wheel travel: the robot's nominal wheel radius is this much too large.
    double odometry_scale = 1.0;
    std::function<bool(const Pose2D&)> blocked;
  };

  FakeBase(FakeTimer& timer, Config config) : timer_(timer), config_(std::move(config)), pose_(config_.start) {
    history_.push_back({timer_.now(), pose_});
    timer_.call_in(config_.step, [this] { step(); });
  }

  void set_wheel_speeds(double left_mps, double right_mps) override {
    left_ = left_mps;
    right_ = right_mps;
    ++commands_;
  }
  void set_handler(std::function<void(const core::ports::OdometryIncrement&)> h) override { handler_ = std::move(h); }

  const Pose2D& pose() const { return pose_; }
  // Linear between steps, clamped to the history's span.
  Pose2D pose_at(Time t) const {
    if (t <= history_.front().first) return history_.front().second;
    for (std::size_t i = 1; i < history_.size(); ++i) {
      if (history_[i].first < t) continue;
      const auto& [ta, a] = history_[i - 1];
      const auto& [tb, b] = history_[i];
      const double f = (t - ta).seconds() / (tb - ta).seconds();
      return {a.x + f * (b.x - a.x), a.y + f * (b.y - a.y),
              core::common::wrap_angle(a.theta + f * core::common::wrap_angle(b.theta - a.theta))};
    }
    return history_.back().second;
  }
  double left_command() const { return left_; }
  double right_command() const { return right_; }
  int commands() const { return commands_; }
  double travelled_m() const { return travelled_m_; }
  // Steps in which the wheels were commanded but the body could not move.
  int blocked_steps() const { return blocked_steps_; }
  // Steps with both wheels commanded backwards (the core drives forwards only, except to escape a stall).
  int reversing_steps() const { return reversing_steps_; }
  // The times at which a run of reversing steps began.
  const std::vector<Time>& reversals() const { return reversals_; }
  void set_blocked(std::function<bool(const Pose2D&)> blocked) { config_.blocked = std::move(blocked); }

 private:
  void step() {
    const double dt = config_.step.seconds();
    const bool reversing = left_ < 0 && right_ < 0;
    if (reversing && !was_reversing_) reversals_.push_back(timer_.now());
    was_reversing_ = reversing;
    reversing_steps_ += reversing ? 1 : 0;
    const double l = left_ * config_.left_scale * dt, r = right_ * config_.right_scale * dt;
    double d = (l + r) / 2, dth = (r - l) / config_.wheel_base_m;
    // Midpoint integration, as DeadReckoning does: with a perfect base, dead reckoning is the truth.
    const double heading = pose_.theta + dth / 2;
    const Pose2D next{pose_.x + d * std::cos(heading), pose_.y + d * std::sin(heading),
                      core::common::wrap_angle(pose_.theta + dth)};
    if (config_.blocked && (d != 0 || dth != 0) && config_.blocked(next)) {
      d = dth = 0;
      ++blocked_steps_;
    } else {
      pose_ = next;
    }
    travelled_m_ += std::abs(d);
    history_.push_back({timer_.now(), pose_});
    if (history_.size() > 2000) history_.erase(history_.begin(), history_.begin() + 1000);
    if (handler_) handler_({timer_.now(), d * config_.odometry_scale, dth * config_.odometry_scale});
    timer_.call_in(config_.step, [this] { step(); });
  }

  FakeTimer& timer_;
  Config config_;
  Pose2D pose_;
  double left_ = 0, right_ = 0;
  int commands_ = 0;
  double travelled_m_ = 0;
  int blocked_steps_ = 0;
  int reversing_steps_ = 0;
  bool was_reversing_ = false;
  std::vector<Time> reversals_;
  std::vector<std::pair<Time, Pose2D>> history_;
  std::function<void(const core::ports::OdometryIncrement&)> handler_;
};

// A smart object as the robot's radio hears it: where it is, what its HELLO reply says, which of its blocks
// it streams when asked (all of them, unless `streams` is false: a mote that answers HELLO and then stays
// silent).
struct ScriptedMote {
  std::uint16_t id = 0;
  std::string name;
  Point2D at;
  std::vector<std::vector<std::uint8_t>> blocks;  // SID = index
  bool streams = true;
  std::optional<std::uint16_t> claimed_blocks = std::nullopt;  // the HELLO reply's block count, if not blocks.size()
};

// The robot's gateway radio and the motes around it. Every mote hears every frame (no range limit, no loss);
// replies come a few ms after the HELLO, in mote order, fragments one every 4 ms; the RSSI register is the
// path-loss model's power at the base's true distance, rounded as the CC2420 does. A SLEEP keeps a mote deaf
// and mute for its duration. Everything the robot sends is logged with its time.
class FakeAir final : public core::ports::Radio {
 public:
  struct Sent {
    Time time;
    core::ports::RadioFrame frame;
    core::protocol::Message message;
  };

  FakeAir(FakeTimer& timer, const FakeBase& base, std::uint16_t address = 0) : timer_(timer), base_(base), address_(address) {}

  void add(ScriptedMote m) { motes_.push_back({std::move(m), Time::zero()}); }

  std::uint16_t address() const override { return address_; }
  void set_receive_handler(std::function<void(const core::ports::ReceivedFrame&)> h) override { on_receive_ = std::move(h); }
  void set_send_done_handler(std::function<void(core::ports::SendStatus)> h) override { on_send_done_ = std::move(h); }
  void set_power(bool on) override { on_ = on; }

  void send(const core::ports::RadioFrame& f) override {
    namespace proto = core::protocol;
    const auto decoded = proto::decode(f.am_type, f.payload);
    if (decoded.message) sent.push_back({timer_.now(), f, *decoded.message});
    timer_.call_in(Time::ms(2), [this] {
      if (on_send_done_) on_send_done_(core::ports::SendStatus::kSent);
    });
    if (!decoded.message) return;
    for (std::size_t k = 0; k < motes_.size(); ++k) {
      Entry& e = motes_[k];
      if (f.destination != core::ports::kBroadcastAddress && f.destination != e.mote.id) continue;
      if (timer_.now() < e.asleep_until) continue;
      if (const auto* hello = std::get_if<proto::Hello>(&*decoded.message)) {
        const auto count = e.mote.claimed_blocks.value_or(static_cast<std::uint16_t>(e.mote.blocks.size()));
        const auto reply = proto::encode(proto::HelloReply{e.mote.id, hello->sequence, count, e.mote.name});
        from_mote(k, Time::ms(10 + 7 * static_cast<std::int64_t>(k)), reply);
      } else if (const auto* sleep = std::get_if<proto::Sleep>(&*decoded.message)) {
        e.asleep_until = std::max(e.asleep_until, timer_.now() + Time::ms(sleep->duration_ms));
      } else if (const auto* request = std::get_if<proto::DescriptorRequest>(&*decoded.message)) {
        if (!e.mote.streams) continue;
        std::int64_t slot = 1;
        for (std::size_t sid = 0; sid < e.mote.blocks.size(); ++sid) {
          if (!request->wants(static_cast<std::uint16_t>(sid))) continue;
          for (const auto& frag : proto::fragment_block(static_cast<std::uint16_t>(sid), e.mote.blocks[sid]))
            from_mote(k, Time::ms(4 * slot++), proto::encode(frag));
        }
      }
    }
  }

  // What the robot sent of one kind, optionally to one destination.
  template <typename M>
  std::vector<Sent> sent_of(std::optional<std::uint16_t> destination = std::nullopt) const {
    std::vector<Sent> out;
    for (const auto& s : sent)
      if (std::holds_alternative<M>(s.message) && (!destination || s.frame.destination == *destination)) out.push_back(s);
    return out;
  }
  std::int8_t rssi_register_at(Point2D mote) const {
    const Pose2D p = base_.pose();
    const double d = std::max(0.05, std::hypot(p.x - mote.x, p.y - mote.y));
    const double reg = std::round(model_.expected_dbm(d) - model_.rssi_offset_dbm);
    return static_cast<std::int8_t>(std::clamp(reg, -128.0, 127.0));
  }
  // Any frame, as if a mote had just sent it (malformed ones included).
  void inject(const core::ports::RadioFrame& f, std::int8_t rssi_register = -20) {
    if (!on_ || !on_receive_) return;
    ++delivered_;
    on_receive_({f, timer_.now(), rssi_register, 100});
  }
  // Frames the motes sent that the robot's radio took in.
  int delivered() const { return delivered_; }

  std::vector<Sent> sent;

 private:
  struct Entry {
    ScriptedMote mote;
    Time asleep_until;
  };

  void from_mote(std::size_t k, Time delay, const core::protocol::Encoded& e) {
    timer_.call_in(delay, [this, k, e] {
      const Entry& m = motes_[k];
      if (timer_.now() < m.asleep_until || !on_ || !on_receive_) return;
      ++delivered_;
      on_receive_({core::ports::RadioFrame{m.mote.id, address_, e.am_type, e.payload}, timer_.now(),
                   rssi_register_at(m.mote.at), 100});
    });
  }

  FakeTimer& timer_;
  const FakeBase& base_;
  std::uint16_t address_;
  core::ranging::PathLossModel model_;
  std::vector<Entry> motes_;
  bool on_ = true;
  int delivered_ = 0;
  std::function<void(const core::ports::ReceivedFrame&)> on_receive_;
  std::function<void(core::ports::SendStatus)> on_send_done_;
};

// A camera that, while streaming, delivers a frame every `period`, exposed for `exposure` before it; the
// test's scene makes the image from the base's true pose at mid-exposure.
class FakeCamera final : public core::ports::Camera {
 public:
  using Scene = std::function<cv::Mat(const Pose2D& true_pose)>;
  struct Config {
    Time period = Time::ms(200);
    Time exposure = Time::ms(10);
    core::ports::CameraIntrinsics intrinsics;
  };

  FakeCamera(FakeTimer& timer, const FakeBase& base, Config config, Scene scene)
      : timer_(timer), base_(base), config_(config), scene_(std::move(scene)) {}

  void set_frame_handler(std::function<void(const core::ports::CameraFrame&)> h) override { handler_ = std::move(h); }
  void set_streaming(bool on) override {
    if (on == streaming()) return;
    if (on) {
      next_ = timer_.call_in(config_.period, [this] { shoot(); });
    } else {
      timer_.cancel(next_);
      next_ = {};
    }
  }
  bool streaming() const { return !next_.is_null(); }
  int frames() const { return static_cast<int>(frame_times_.size()); }
  const std::vector<Time>& frame_times() const { return frame_times_; }  // exposure ends

 private:
  void shoot() {
    next_ = timer_.call_in(config_.period, [this] { shoot(); });
    core::ports::CameraFrame f;
    f.exposure_end = timer_.now();
    f.exposure_start = f.exposure_end - config_.exposure;
    f.intrinsics = config_.intrinsics;
    f.image = scene_(base_.pose_at(f.exposure_start + Time::ns(config_.exposure.count_ns() / 2)));
    frame_times_.push_back(f.exposure_end);
    if (handler_) handler_(f);
  }

  FakeTimer& timer_;
  const FakeBase& base_;
  Config config_;
  Scene scene_;
  core::ports::TimerHandle next_;
  std::vector<Time> frame_times_;
  std::function<void(const core::ports::CameraFrame&)> handler_;
};

// Everything the tests hear from the core, recorded: the one observer the tests give the core.
class Recorder final : public core::robot::RobotObserver {
 public:
  struct Recognised {
    Time time;
    std::uint16_t target = 0;
    bool present = false;
  };

  explicit Recorder(core::robot::Explorer& explorer) { explorer.set_observer(this); }
  explicit Recorder(core::robot::Mission& mission) : mission_(&mission) { mission.set_observer(this); }

  void on_range_observation(const core::slam::RangeObservation& o) override { observations.push_back(o); }
  void on_odometry(const core::ports::OdometryIncrement&) override { ++odometry; }
  void on_exclusion(const core::slam::MoteExclusion& e) override { exclusions.push_back(e); }
  void on_camera_fix(const core::slam::CameraFix& f) override { camera_fixes.push_back(f); }
  void on_mission_event(const core::robot::MissionEvent& e) override {
    events.push_back(e);
    poses.push_back(mission_ ? mission_->pose() : Pose2D{});
  }
  void on_recognition(const core::ports::CameraFrame& f, const core::vision::Recognition& r, std::uint16_t target) override {
    recognitions.push_back({f.exposure_end, target, r.present});
  }

  std::vector<core::robot::MissionEvent> of(const std::string& type) const {
    std::vector<core::robot::MissionEvent> out;
    for (const auto& e : events)
      if (is(e, type)) out.push_back(e);
    return out;
  }
  std::optional<core::robot::MissionEvent> first(const std::string& type) const {
    for (const auto& e : events)
      if (is(e, type)) return e;
    return std::nullopt;
  }
  // The mission's pose when the first event of `type` came.
  std::optional<Pose2D> pose_at_first(const std::string& type) const {
    for (std::size_t i = 0; i < events.size(); ++i)
      if (is(events[i], type)) return poses[i];
    return std::nullopt;
  }
  int count(const std::string& type) const { return static_cast<int>(of(type).size()); }
  std::optional<core::robot::MissionEvent> last(const std::string& type) const {
    for (auto it = events.rbegin(); it != events.rend(); ++it)
      if (is(*it, type)) return *it;
    return std::nullopt;
  }
  // The event types in order, for a failure message.
  std::string story() const {
    std::string s;
    for (const auto& e : events)
      s += std::to_string(e.time.seconds()) + " " + core::robot::to_string(e.type) + " " + std::to_string(e.mote_id) +
           " " + e.detail + "\n";
    return s;
  }

  std::vector<core::robot::MissionEvent> events;
  std::vector<Pose2D> poses;  // the mission's pose at each event
  std::vector<core::slam::RangeObservation> observations;
  std::vector<Recognised> recognitions;
  std::vector<core::slam::MoteExclusion> exclusions;
  std::vector<core::slam::CameraFix> camera_fixes;  // every fix into SLAM, the tests' own included
  int odometry = 0;

 private:
  // Events are named as the event log names them.
  static bool is(const core::robot::MissionEvent& e, const std::string& type) { return core::robot::to_string(e.type) == type; }

  core::robot::Mission* mission_ = nullptr;
};

}  // namespace smartobj::testing
