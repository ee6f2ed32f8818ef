#include "sim/cosim/fault_setup.hpp"

namespace smartobj::sim::cosim {

std::unique_ptr<faults::FaultInjector> make_fault_injector(
    RunRig& rig, output::EventLog& events, std::function<void(std::size_t, const core::common::Pose2D&)> on_object_moved) {
  if (rig.scenario.faults.empty()) return nullptr;
  faults::FaultTargets t{rig.sim, rig.streams, rig.mote_timer, rig.world, rig.medium,
                         rig.camera_port ? &*rig.camera_port : nullptr, rig.cam ? &*rig.cam : nullptr,
                         {}, {}, events, [&rig] { return rig.explorer().slam().pose(); }, {}};
  if (rig.scene)
    for (const auto& solid : rig.scene->objects) t.scene_object_names.push_back(solid.name);
  t.on_object_moved = std::move(on_object_moved);
  for (auto& m : rig.object_motes) t.motes.push_back({m.object->name, m.node, &m.firmware, m.position});
  return std::make_unique<faults::FaultInjector>(rig.scenario, std::move(t));
}

}  // namespace smartobj::sim::cosim
