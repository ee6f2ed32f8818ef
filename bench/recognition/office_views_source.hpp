#pragma once
// Mission-like views of the office scenario, without the mission: the scene, camera (1 m mast, pitch
// -10 deg) and descriptor clouds exactly as the co-simulator builds them (scene_setup, descriptor_store
// with the scenario's mission.descriptors), and frames rendered from where the robot stands when it
// scans: 1.0-1.8 m from a target in free floor space (clear of walls, furniture and floor objects, with
// a line of sight), facing it with a yaw offset (the object not centred), still or turning at the
// mission's scan rate (real rotation blur from the pose history). Targets are the smart objects and
// the look-alike dummies (for false positives).
#include <cstdint>
#include <filesystem>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include <opencv2/core.hpp>

#include "core/ports/camera.hpp"
#include "core/vision/descriptor_cloud.hpp"
#include "sim/scenario/scenario.hpp"

namespace smartobj::sim::camera {
class SimulatedCamera;
struct Scene;
}

namespace smartobj::bench::recognition {

struct OfficeViewConfig {
  std::string scenario = "scenarios/office.yaml";
  std::uint64_t seed = 1;
  double min_distance_m = 1.0;   // robot centre to the target's axis
  double max_distance_m = 1.8;
  double max_yaw_offset_rad = 0.436;  // +-25 deg between the robot's heading and the target
  double turn_rate_rad_s = 0.52;      // MissionConfig::scan_turn_rate_rad_s
  double robot_radius_m = 0.30;       // clearance kept from walls, furniture and floor objects
  std::optional<std::filesystem::path> cache_dir;  // descriptor cache (default_cache_dir() when unset)
  // Overrides of the scenario's mission.descriptors (empty / 0 = the scenario's values).
  std::vector<double> distances_m;
  double step_deg = 0;
  std::size_t budget_bytes = 0;
  int ref_supersample = 1;  // reference_images() only (diagnosis)
};

struct OfficeTarget {
  std::string name;
  bool smart = false;      // true: has a cloud (index into clouds() = index into smart targets)
  int cloud = -1;
};

struct OfficeView {
  core::ports::CameraFrame frame;
  int target = -1;                   // index into targets()
  double omega_rad_s = 0;            // robot yaw rate during the exposure (0 = still)
  double exposure_s = 0;
  double distance_m = 0;             // camera to target axis
  double camera_pitch_rad = 0;       // the mount's (negative down)
  double yaw_offset_rad = 0;         // heading minus bearing to the target
  cv::Point2f centre;                // projection of the target's centre (px)
  std::vector<cv::Point2f> outline;  // convex hull of its projected bounding box (px)
  double width_px = 0;               // outline width
  bool valid = false;                // false: no free viewpoint found
  // Outline of each cloud's object in this frame (empty when behind the camera): another smart object
  // may be in view, and its cloud saying present there is a true detection, not a false positive.
  std::vector<std::vector<cv::Point2f>> cloud_outlines;
};

class OfficeViewsSource {
 public:
  explicit OfficeViewsSource(OfficeViewConfig params);
  ~OfficeViewsSource();

  const std::vector<OfficeTarget>& targets() const { return targets_; }
  const std::vector<core::vision::DescriptorCloud>& clouds() const { return clouds_; }
  const std::vector<std::string>& cloud_names() const { return cloud_names_; }
  const sim::scenario::DescriptorConfig& descriptor_settings() const { return settings_; }
  // View `k` of target `t`; the viewpoint depends only on (seed, t, k), so turning=false/true give the
  // same viewpoint still and blurred (paired comparison).
  OfficeView view(int target, int k, bool turning);
  // The sharp reference views the cloud of smart target `target` is built from (for inspection).
  std::vector<cv::Mat> reference_images(int target) const;

 private:
  bool free_at(const core::common::Point2D& p) const;
  bool line_of_sight(const core::common::Point2D& from, int target) const;

  std::vector<cv::Point2f> outline_of(int object, const void* camera_pose) const;
  OfficeViewConfig params_;
  std::vector<int> cloud_object_;  // cloud index -> index into scenario_.objects
  sim::scenario::Scenario scenario_;
  sim::scenario::DescriptorConfig settings_;
  std::vector<OfficeTarget> targets_;
  std::vector<int> target_object_;  // index into scenario_.objects
  std::vector<core::vision::DescriptorCloud> clouds_;
  std::vector<std::string> cloud_names_;
  std::unique_ptr<sim::camera::SimulatedCamera> camera_;
  std::unique_ptr<sim::camera::Scene> scene_;
};

}  // namespace smartobj::bench::recognition
