#pragma once
// Inside the mission only (core/robot/mission*.cpp): what it knows about the object it is after, and the
// number formatting of its event details. The mission is one state machine in five files: the phases
// (mission.cpp), which target next and how a target ends (mission_targets.cpp), travel to viewpoints
// (mission_travel.cpp), Discovery Mode and the descriptor transfer (mission_transfer.cpp), and the camera:
// scanning, recognising, refining, labelling and the floor compass (mission_camera.cpp).
#include <cstddef>
#include <memory>
#include <optional>
#include <sstream>
#include <string>
#include <vector>

#include "core/robot/mission.hpp"
#include "core/robot/viewpoints.hpp"
#include "core/vision/descriptor_cloud.hpp"
#include "core/vision/recogniser.hpp"

namespace smartobj::core::robot {

// The names every mission file uses (this header is included by those files only).
using common::Point2D;
using common::Pose2D;
using common::Time;
using Event = MissionEventType;

// What the mission knows about the object it is after.
struct Mission::Target {
  std::uint16_t id = 0;
  std::string name;
  Point2D coarse;                          // radio-only estimate when chosen, then at each scan
  Point2D ring_centre;                     // the estimate the last viewpoint was chosen around
  int failed_sweeps = 0;                   // scans that ended without the object
  std::vector<double> described_headings;  // of the frames described in this sweep (scan_frame_spacing_rad)
  std::vector<Viewpoint> viewpoints;       // tried so far
  vision::DescriptorCloud cloud;           // the recogniser keeps a pointer to it
  std::unique_ptr<vision::Recogniser> recogniser;
  // Features of the cloud's method when its manufacturer used another than the robot's own (the
  // matcher compares like with like); null otherwise.
  std::unique_ptr<vision::FeatureExtractor> extractor;
  std::size_t cloud_size = 0;
  std::vector<double> scan_headings;       // robot headings the sweep turns to, in order
  std::size_t scan_step = 0;
  int scan_frames = 0;                     // frames the camera delivered during this sweep
  std::optional<Point2D> sighting;         // where the scan saw it
  std::optional<Point2D> facing;           // what the robot turns to face before refining
  std::vector<Point2D> refined;            // stand-off detections
  std::vector<Point2D> refined_relative;   // the same in the robot frame
  Point2D sighting_relative;
  Time sighting_time, last_seen;
  int refine_frames_seen = 0;
  std::vector<Point2D> unconfirmed;       // sightings no still frame confirmed, one per viewpoint
  bool looked_closer = false;              // the second look from standoff_near_m was taken
  double nearest_framed_m = 0;             // robot to object: nearer, the sighted object leaves the frame
};

// The extractor for the camera's frames of a cloud of method `m` (mission.cpp).
std::unique_ptr<vision::FeatureExtractor> frame_extractor(vision::Method m, int max_features);
// The time a phase driving `path` from `from` may take: at_least, or twice the path at cruise speed (mission.cpp).
common::Time drive_allowance(common::Time at_least, common::Point2D from, const std::vector<common::Point2D>& path,
                             double cruise_speed_mps);

namespace mission_text {

inline std::string fixed(double v, int digits = 2) {
  std::ostringstream s;
  s.setf(std::ios::fixed);
  s.precision(digits);
  s << v;
  return s.str();
}

inline std::string xy(Point2D p) { return "(" + fixed(p.x) + ", " + fixed(p.y) + ")"; }

}  // namespace mission_text

using mission_text::fixed;
using mission_text::xy;

}  // namespace smartobj::core::robot
