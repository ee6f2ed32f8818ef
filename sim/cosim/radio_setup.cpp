#include "sim/cosim/radio_setup.hpp"

#include "core/protocol/messages.hpp"

namespace smartobj::sim::cosim {

std::vector<radio::RadioWall> radio_walls(const scenario::Scenario& s) {
  std::vector<radio::RadioWall> walls;
  for (const auto& w : s.walls) {
    const double loss = s.materials.at(w.material).loss_db;
    const std::size_t n = w.closed ? w.points.size() : w.points.size() - 1;
    for (std::size_t k = 0; k < n; ++k)
      walls.push_back({w.points[k], w.points[(k + 1) % w.points.size()], loss, w.material});
  }
  return walls;
}

std::vector<SmartObjectMote> add_object_motes(
    const scenario::Scenario& s, radio::Medium& medium, core::ports::Timer& timer,
    const kernel::RandomStreams& streams,
    const std::function<std::vector<core::mote::DescriptorBlock>(const scenario::SceneObject&)>& blocks_for) {
  std::vector<SmartObjectMote> motes;
  for (const auto& o : s.objects) {
    if (!o.is_smart()) continue;
    auto at = std::make_shared<core::common::Point2D>(core::common::Point2D{o.pose.x, o.pose.y});
    radio::RadioNode& node = medium.add_node(*o.mote_id, [at] { return *at; });
    core::mote::MoteConfig config;
    config.id = *o.mote_id;
    config.name = core::protocol::hello_name(o.name);
    config.blocks = blocks_for(o);
    config.payload_bytes = s.radio.phy.payload_bytes;
    auto firmware = std::make_unique<core::mote::MoteFirmware>(
        std::move(config), node, timer, streams.stream("mote." + std::to_string(*o.mote_id)));
    motes.push_back({&o, &node, std::move(firmware), std::move(at)});
  }
  return motes;
}

radio::PositionProvider robot_mote_position(const world::World& world, const scenario::Mount& mount) {
  return [&world, mount] { return world.pose().transform({mount.x_m, mount.y_m}); };
}

}  // namespace smartobj::sim::cosim
