#include "sim/cosim/map_animation.hpp"

#include <algorithm>
#include <cassert>

#include "sim/cosim/map_snapshots.hpp"
#include "sim/cosim/run_recorder.hpp"
#include "sim/cosim/run_rig.hpp"

namespace smartobj::sim::cosim {

namespace {

using core::common::Time;

constexpr double kPixelsPerMetre = 80.0;  // as map.png, unless the building is wider than kMaxWidthPx allows

void grow(scenario::Bounds& view, const scenario::Bounds& more) {
  view.min = {std::min(view.min.x, more.min.x), std::min(view.min.y, more.min.y)};
  view.max = {std::max(view.max.x, more.max.x), std::max(view.max.y, more.max.y)};
}

// Every `stride`-th particle, at most `limit` of them.
std::vector<core::common::Point2D> thinned(const std::vector<core::common::Point2D>& cloud, std::size_t limit) {
  const std::size_t stride = (cloud.size() + limit - 1) / limit;
  if (stride <= 1) return cloud;
  std::vector<core::common::Point2D> out;
  for (std::size_t k = 0; k < cloud.size(); k += stride) out.push_back(cloud[k]);
  return out;
}

}  // namespace

MapAnimation::MapAnimation(const RunRig& rig, const RunRecorder& recorder, const MapSnapshots& snapshots, Time period)
    : rig_(rig), recorder_(recorder), snapshots_(snapshots), period_(period) {
  assert(period > Time::zero());
}

void MapAnimation::on_sample() {
  const Time now = rig_.sim.now();
  if (now < next_due_) return;
  keep();
  // The next multiple of the period after now.
  next_due_ = Time::ns((now.count_ns() / period_.count_ns() + 1) * period_.count_ns());
}

void MapAnimation::keep() {
  Frame f;
  f.time = rig_.sim.now();
  f.samples = recorder_.record().truth.size();
  f.content = snapshots_.current_estimates();
  for (auto& cloud : f.content.particle_clouds) cloud = thinned(cloud, kMaxParticlesPerCloud);
  f.content.poses = {{"robot (true)", rig_.world.pose(), cv::Scalar(60, 170, 60)},
                     {"robot (SLAM)", rig_.explorer().slam().pose(), cv::Scalar(200, 120, 0)}};
  frames_.push_back(std::move(f));
}

void MapAnimation::finish(output::RunRecord& record) {
  if (frames_.empty() || frames_.back().time < rig_.sim.now()) keep();
  const scenario::Scenario& s = rig_.scenario;
  const std::vector<output::PathLayer> all_paths = snapshots_.paths(frames_.back().samples);
  // One view for every frame: the whole run's paths and every frame's estimates.
  output::MapContent whole;
  whole.scenario = &s;
  whole.paths = all_paths;
  scenario::Bounds view = output::map_view(whole);
  for (auto& f : frames_) {
    f.content.scenario = &s;
    grow(view, output::map_view(f.content));
  }
  // The plot takes about 0.8 of a picture's width, the axis labels and margins the rest.
  const double ppm = std::min(kPixelsPerMetre, kMaxWidthPx * 0.8 / std::max(1e-9, view.max.x - view.min.x));
  std::optional<camera::VideoRecorder> video;
  for (auto& f : frames_) {
    f.content.view = view;
    for (const auto& layer : all_paths)
      f.content.paths.push_back(
          {layer.label, core::io::Trajectory(layer.path.begin(), layer.path.begin() + static_cast<std::ptrdiff_t>(f.samples)),
           layer.color});
    const cv::Mat img = output::draw_map(f.content, ppm);
    if (!video) video.emplace((staging_.path() / "map.mp4").string(), kFramesPerSecond, img.size());
    video->write(img);
    f.content = {};  // drawn: its particles are no longer needed
  }
  codec_ = video->codec();
  const std::filesystem::path path = video->path();
  video.reset();  // closes the file
  record.staged_files[path.filename().string()] = path;
}

}  // namespace smartobj::sim::cosim
