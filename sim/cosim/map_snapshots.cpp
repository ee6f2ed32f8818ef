#include "sim/cosim/map_snapshots.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <vector>


#include "sim/cosim/mote_scoring.hpp"
#include "sim/cosim/object_scoring.hpp"
#include "sim/cosim/run_recorder.hpp"
#include "sim/cosim/run_rig.hpp"
#include "sim/output/picture_encoding.hpp"

namespace smartobj::sim::cosim {

namespace {

using core::common::Time;

constexpr Time kCloudSnapshotPeriod = Time::s(20);
constexpr int kMaxCloudSnapshots = 12;  // counted with the milestones' pictures before them
const cv::Scalar kOdometryColour(40, 40, 220), kSlamColour(200, 120, 0), kTruthColour(60, 170, 60);

}  // namespace

MapSnapshots::MapSnapshots(const RunRig& rig, RunRecorder& recorder, const MoteScoring& scoring)
    : rig_(rig), recorder_(recorder), scoring_(scoring) {}

output::MapContent MapSnapshots::current_map() const {
  output::MapContent map = current_estimates();
  map.paths = paths(recorder_.record().truth.size());
  return map;
}

output::MapContent MapSnapshots::current_estimates() const {
  const scenario::Scenario& s = rig_.scenario;
  const auto& slam = rig_.explorer().slam();
  output::MapContent map;
  map.title = s.name + "  seed " + std::to_string(s.run.seed) + "  t = " +
              std::to_string(static_cast<long long>(std::llround(rig_.sim.now().seconds()))) + " s";
  map.motes = scoring_.map_marks(slam);
  for (const auto& cloud : slam.particle_clouds()) {
    std::vector<core::common::Point2D> pts;
    pts.reserve(cloud.particles.size());
    for (const auto& p : cloud.particles) pts.push_back({p.x, p.y});
    map.particle_clouds.push_back(std::move(pts));
  }
  if (rig_.mission) map.labels = label_marks(s, rig_.mission->labels());
  return map;
}

std::vector<output::PathLayer> MapSnapshots::paths(std::size_t samples) const {
  const output::RunRecord& record = recorder_.record();
  const auto first = [samples](const core::io::Trajectory& t) {
    return core::io::Trajectory(t.begin(), t.begin() + static_cast<std::ptrdiff_t>(std::min(samples, t.size())));
  };
  return {{"odometry", first(record.odometry), kOdometryColour},
          {"SLAM", first(recorder_.slam_path()), kSlamColour},
          {"true path", first(record.truth), kTruthColour}};
}

void MapSnapshots::take(const std::string& tag) {
  if (!rig_.scenario.run.outputs.map_png) return;
  output::MapContent map = current_map();
  map.scenario = &rig_.scenario;
  const std::vector<std::uint8_t> png = output::encode_drawing_png(output::draw_map(map));
  const Time now = rig_.sim.now();
  char name[96];
  std::snprintf(name, sizeof name, "maps/%02d_t%04lld_%s.png", taken_++, static_cast<long long>(std::llround(now.seconds())),
                tag.c_str());
  recorder_.record().extra_files[name] = std::string(png.begin(), png.end());
  last_taken_ = now;
}

void MapSnapshots::on_sample() {
  const auto& mission = rig_.mission;
  if (mission && mission->phase() == core::robot::MissionPhase::kExplore && taken_ < kMaxCloudSnapshots &&
      rig_.sim.now() - last_taken_ >= kCloudSnapshotPeriod && !rig_.explorer().slam().particle_clouds().empty())
    take("particles");
}

}  // namespace smartobj::sim::cosim
