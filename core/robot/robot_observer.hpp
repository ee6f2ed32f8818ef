#pragma once
// What the robot's software reports to its host, through one interface: SLAM's whole input sequence (for a
// replay log), the motes discovery finds, the transfers it completes, the mission's events and the frames
// its recogniser examined. Each report is made after the core has used what it reports. Every method does
// nothing by default, so a host overrides only what it records.
#include <cstdint>

namespace smartobj::core::ports {
struct OdometryIncrement;
struct CameraFrame;
}  // namespace smartobj::core::ports
namespace smartobj::core::slam {
struct RangeObservation;
struct CameraFix;
struct HeadingFix;
struct MoteExclusion;
}  // namespace smartobj::core::slam
namespace smartobj::core::protocol {
struct CompletedBlock;
}  // namespace smartobj::core::protocol
namespace smartobj::core::vision {
struct Recognition;
}  // namespace smartobj::core::vision

namespace smartobj::core::robot {

struct RssiObservation;
struct DiscoveredMote;
struct TransferStatus;
struct MissionEvent;

class RobotObserver {
 public:
  virtual ~RobotObserver() = default;
  // SLAM's inputs, in the order SLAM took them: a replay of these reproduces its estimates.
  virtual void on_odometry(const ports::OdometryIncrement&) {}
  virtual void on_range_observation(const slam::RangeObservation&) {}
  virtual void on_camera_fix(const slam::CameraFix&) {}
  virtual void on_heading_fix(const slam::HeadingFix&) {}
  virtual void on_exclusion(const slam::MoteExclusion&) {}
  // Discovery's: every valid packet's RSSI (the Explorer turns it into SLAM's range observation and reports
  // that instead; a host of Discovery alone sees it), a mote's first HELLO reply, every new descriptor block and
  // every finished transfer.
  virtual void on_rssi(const RssiObservation&) {}
  virtual void on_mote_discovered(const DiscoveredMote&) {}
  virtual void on_block(const protocol::CompletedBlock&) {}
  virtual void on_transfer(const TransferStatus&) {}
  // The mission's: its events, and every frame the recogniser examined with the target it looked for.
  virtual void on_mission_event(const MissionEvent&) {}
  virtual void on_recognition(const ports::CameraFrame&, const vision::Recognition&, std::uint16_t /*target*/) {}
};

// Passes every report on to the next observer (with none, drops it). A part of the core that needs some
// reports of a part it owns (Explorer those of its Discovery, Mission those of its Explorer) overrides
// them, uses them and passes on what the host should see.
class ObserverRelay : public RobotObserver {
 public:
  void set_next(RobotObserver* next) { next_ = next; }

  void on_odometry(const ports::OdometryIncrement& x) override { if (next_) next_->on_odometry(x); }
  void on_range_observation(const slam::RangeObservation& x) override { if (next_) next_->on_range_observation(x); }
  void on_camera_fix(const slam::CameraFix& x) override { if (next_) next_->on_camera_fix(x); }
  void on_heading_fix(const slam::HeadingFix& x) override { if (next_) next_->on_heading_fix(x); }
  void on_exclusion(const slam::MoteExclusion& x) override { if (next_) next_->on_exclusion(x); }
  void on_rssi(const RssiObservation& x) override { if (next_) next_->on_rssi(x); }
  void on_mote_discovered(const DiscoveredMote& x) override { if (next_) next_->on_mote_discovered(x); }
  void on_block(const protocol::CompletedBlock& x) override { if (next_) next_->on_block(x); }
  void on_transfer(const TransferStatus& x) override { if (next_) next_->on_transfer(x); }
  void on_mission_event(const MissionEvent& x) override { if (next_) next_->on_mission_event(x); }
  void on_recognition(const ports::CameraFrame& f, const vision::Recognition& r, std::uint16_t target) override {
    if (next_) next_->on_recognition(f, r, target);
  }

 private:
  RobotObserver* next_ = nullptr;
};

}  // namespace smartobj::core::robot
