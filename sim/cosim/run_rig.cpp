#include "sim/cosim/run_rig.hpp"

#include <functional>
#include <memory>
#include <optional>
#include <stdexcept>
#include <string>

#include "sim/cosim/cloud_prefetch.hpp"
#include "sim/cosim/cloud_progress.hpp"
#include "sim/cosim/descriptor_store.hpp"
#include "sim/cosim/mission_setup.hpp"
#include "sim/cosim/robot_setup.hpp"
#include "sim/cosim/scene_setup.hpp"

namespace smartobj::sim::cosim {

namespace {

// The blocks every smart object's mote holds: none when no mission will ask for them. All clouds are fetched
// at once (in parallel) on the first call.
std::function<std::vector<core::mote::DescriptorBlock>(const scenario::SceneObject&)> blocks_source(
    const scenario::Scenario& s, const camera::Scene* scene, CloudProgress& progress) {
  if (!s.mission || !scene) return [](const scenario::SceneObject&) { return std::vector<core::mote::DescriptorBlock>{}; };
  auto clouds = std::make_shared<std::optional<CloudsByObject>>();
  return [&s, scene, clouds, &progress](const scenario::SceneObject& o) {
    if (!*clouds) *clouds = fetch_clouds(s, *scene, camera_config(s), default_cache_dir(), progress);
    const auto it = (*clouds)->find(o.name);
    if (it == (*clouds)->end()) throw std::logic_error("no descriptor cloud for object " + o.name);
    return it->second;
  };
}

std::size_t smart_objects(const scenario::Scenario& s) {
  std::size_t n = 0;
  for (const auto& o : s.objects) n += o.is_smart() ? 1 : 0;
  return n;
}

}  // namespace

RunRig::RunRig(const scenario::Scenario& s, std::ostream* progress)
    : scenario(s),
      clouds(progress, s.mission ? smart_objects(s) : 0),
      streams(s.run.seed),
      world(s, streams.stream("world.encoders")),
      timer(sim, kernel::Cost::kMissionLogic),
      mote_timer(sim, kernel::Cost::kRadio),
      odometry(world),
      medium(sim, s.radio, streams, radio_walls(s)),
      robot_mote(medium.add_node(kRobotMoteAddress, robot_mote_position(world, s.robot.mote_mount))),
      scene(s.mission ? std::optional<camera::Scene>(scene_from_scenario(s)) : std::nullopt),
      object_motes(add_object_motes(s, medium, mote_timer, streams, blocks_source(s, scene ? &*scene : nullptr, clouds))) {
  clouds.finish();
  sim.set_cost_meter(&costs);
  robot_mote.set_handler_cost(kernel::Cost::kMissionLogic);
  if (s.mission) {
    cam.emplace(*scene, camera_config(s), streams.stream("camera").next_u64());
    cam->set_cost_meter(&costs);
    camera_port.emplace(sim, *cam, [this](core::common::Time t) { return world.history().pose_at(t); });
    mission = std::make_unique<core::robot::Mission>(mission_config(s), world, odometry, robot_mote, timer,
                                                     *camera_port, streams.stream("slam"));
    explorer_ptr = &mission->explorer();
  } else {
    explorer_only = std::make_unique<core::robot::Explorer>(explorer_config(s), world, odometry, robot_mote, timer,
                                                            streams.stream("slam"));
    explorer_ptr = explorer_only.get();
  }
  explorer_ptr->set_work_meter(&costs);
}

// The mission takes its explorer's reports first (Mission::set_observer).
void RunRig::observe_core(core::robot::RobotObserver* observer) {
  if (mission) mission->set_observer(observer);
  else explorer().set_observer(observer);
}

void RunRig::start_core() {
  if (mission) mission->start();
  else explorer().start();
}

bool RunRig::finished() const { return mission ? mission->done() : explorer().driver().follower().finished(); }

std::size_t RunRig::route_size() const {
  return mission ? mission->exploration_route().size() : scenario.route.waypoints.size();
}

}  // namespace smartobj::sim::cosim
