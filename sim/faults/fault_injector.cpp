#include "sim/faults/fault_injector.hpp"

#include <cmath>
#include <stdexcept>
#include <string>

namespace smartobj::sim::faults {

using core::common::Time;
using scenario::FaultKind;
using Category = scenario::EventCategory;

namespace {

constexpr Time kBatteryCheckPeriod = Time::s(1);
constexpr Time kPoseSamplePeriod = Time::ms(100);

nlohmann::ordered_json xy(core::common::Point2D p) { return nlohmann::ordered_json::array({p.x, p.y}); }

}  // namespace

FaultInjector::FaultInjector(const scenario::Scenario& scenario, FaultTargets targets)
    : scenario_(scenario), t_(std::move(targets)) {
  bool interference = false;
  const std::vector<std::string> streams = scenario::fault_stream_names(scenario_.faults);
  for (std::size_t i = 0; i < scenario_.faults.size(); ++i) {
    const auto& f = scenario_.faults[i];
    State& st = state_.emplace_back();
    st.rng = t_.streams.stream(streams[i]);
    interference = interference || f.kind == FaultKind::kInterference;
    if (f.kind == FaultKind::kCameraOutage && !t_.camera)
      throw std::invalid_argument("faults[" + std::to_string(i) + "]: a camera outage needs a mission (the camera runs only in one)");
  }
  if (interference) t_.medium.set_injected_loss([this](std::uint16_t, core::common::Point2D at) { return lose_frame(at); });
}

void FaultInjector::start() {
  bool track_pose = false;
  for (std::size_t i = 0; i < scenario_.faults.size(); ++i) {
    const auto& f = scenario_.faults[i];
    t_.sim.schedule_at(Time::from_seconds(f.at_s), [this, i] { begin(i); });
    if (f.until_s) t_.sim.schedule_at(Time::from_seconds(*f.until_s), [this, i] { end(i); });
    if (f.kind == FaultKind::kKidnap || f.kind == FaultKind::kSlipperyFloor) {
      state_[i].recovery.emplace(Time::from_seconds(f.at_s));
      track_pose = true;
    }
  }
  if (track_pose && t_.estimate) t_.sim.schedule_periodic(Time::zero(), kPoseSamplePeriod, [this] { sample_pose(); });
}

FaultMote& FaultInjector::mote(const std::string& name) {
  for (auto& m : t_.motes)
    if (m.name == name) return m;
  throw std::logic_error("fault names mote '" + name + "', which the run does not have");
}

std::uint16_t FaultInjector::mote_id(const std::string& name) const {
  for (const auto& o : scenario_.objects)
    if (o.name == name && o.mote_id) return *o.mote_id;
  throw std::logic_error("fault names mote '" + name + "', which the run does not have");
}

void FaultInjector::log(std::size_t i, const char* type, nlohmann::ordered_json fields) {
  if (!t_.events.wants(Category::kFault)) return;
  nlohmann::ordered_json f{{"fault", i}, {"kind", scenario::fault_kind_info(scenario_.faults[i].kind).name}};
  if (!scenario_.faults[i].name.empty()) f["name"] = scenario_.faults[i].name;
  for (auto& [k, v] : fields.items()) f[k] = v;
  t_.events.add(t_.sim.now(), Category::kFault, type, f);
}

void FaultInjector::power_fail(std::size_t i) {
  FaultMote& m = mote(scenario_.faults[i].mote);
  if (*m.firmware) {
    state_[i].saved_config = (*m.firmware)->config();
    m.firmware->reset();  // its timers cancelled, its handlers off the radio: the firmware's state is gone
  }
  m.node->set_power(false);
}

// A power cycle: the firmware starts afresh (nothing pending, awake), its jitter from the fault's own stream.
void FaultInjector::reboot(std::size_t i) {
  FaultMote& m = mote(scenario_.faults[i].mote);
  if (*m.firmware) return;  // another fault already brought it back
  m.node->set_power(true);
  *m.firmware = std::make_unique<core::mote::MoteFirmware>(state_[i].saved_config, *m.node, t_.timer,
                                                          core::common::Rng(state_[i].rng.next_u64()));
}

void FaultInjector::check_battery(std::size_t i) {
  State& s = state_[i];
  const auto& f = scenario_.faults[i];
  FaultMote& m = mote(f.mote);
  const double spent = m.node->energy(t_.sim.now()).total_joules() - s.energy_at_start_j;
  if (spent < f.capacity_j) {
    t_.sim.schedule_in(kBatteryCheckPeriod, [this, i] { check_battery(i); });
    return;
  }
  s.began = true;
  s.began_s = t_.sim.now().seconds();
  power_fail(i);
  log(i, "fault_start", {{"mote", mote_id(f.mote)}, {"spent_j", spent}});
}

bool FaultInjector::lose_frame(core::common::Point2D at) {
  for (std::size_t i = 0; i < scenario_.faults.size(); ++i) {
    const auto& f = scenario_.faults[i];
    State& s = state_[i];
    if (f.kind != FaultKind::kInterference || !s.began || s.ended) continue;
    if (f.area && !f.area->contains(at)) continue;
    if (s.rng.bernoulli(f.loss_rate)) {
      ++s.frames_lost;
      return true;
    }
  }
  return false;
}

void FaultInjector::sample_pose() {
  const core::common::Pose2D truth = t_.world.pose(), est = t_.estimate();
  const double error = std::hypot(truth.x - est.x, truth.y - est.y);
  for (auto& s : state_)
    if (s.recovery) s.recovery->observe(t_.sim.now(), error);
}

void FaultInjector::begin(std::size_t i) {
  const auto& f = scenario_.faults[i];
  State& s = state_[i];
  if (f.kind == FaultKind::kBattery) {  // armed now; it begins when the battery is spent
    s.energy_at_start_j = mote(f.mote).node->energy(t_.sim.now()).total_joules();
    check_battery(i);
    return;
  }
  s.began = true;
  s.began_s = t_.sim.now().seconds();
  if (s.recovery && t_.estimate) sample_pose();  // the error the fault starts from, before it acts
  nlohmann::ordered_json fields = nlohmann::ordered_json::object();
  switch (f.kind) {
    case FaultKind::kMoteOff:
      power_fail(i);
      fields["mote"] = mote_id(f.mote);
      break;
    case FaultKind::kTxPower: {
      radio::RadioNode& node = *mote(f.mote).node;
      s.saved_tx_power_dbm = node.tx_power_dbm();
      node.set_tx_power_dbm(f.tx_power_dbm);
      fields["mote"] = mote_id(f.mote);
      fields["tx_dbm"] = f.tx_power_dbm;
      break;
    }
    case FaultKind::kInterference:
      fields["loss_rate"] = f.loss_rate;
      if (f.area) fields["area"] = {xy(f.area->min), xy(f.area->max)};
      break;
    case FaultKind::kCameraOutage: t_.camera->set_outage(true); break;
    case FaultKind::kKidnap: {
      const core::common::Pose2D from = t_.world.pose();
      t_.world.teleport(f.to);
      fields["from"] = xy({from.x, from.y});
      fields["to"] = xy({f.to.x, f.to.y});
      break;
    }
    case FaultKind::kSlipperyFloor:
      s.handle = t_.world.add_slip_patch(f.area->min, f.area->max, f.slip);
      fields["slip"] = f.slip;
      fields["area"] = {xy(f.area->min), xy(f.area->max)};
      break;
    case FaultKind::kBlockedPassage:
      s.handle = t_.world.add_blockage(f.area->min, f.area->max);
      fields["area"] = {xy(f.area->min), xy(f.area->max)};
      break;
    case FaultKind::kObjectMoved: {
      for (std::size_t k = 0; k < scenario_.objects.size(); ++k) {
        const auto& o = scenario_.objects[k];
        if (o.name != f.object) continue;
        t_.world.move_object(k, f.to);
        if (t_.renderer)
          for (std::size_t j = 0; j < t_.renderer->renderer().object_count(); ++j)
            if (t_.scene_object_names.at(j) == o.name) t_.renderer->renderer().set_object_pose(j, f.to);
        for (auto& m : t_.motes)
          if (m.name == o.name) *m.position = {f.to.x, f.to.y};
        fields["from"] = xy({o.pose.x, o.pose.y});
        if (t_.on_object_moved) t_.on_object_moved(k, f.to);
      }
      fields["object"] = f.object;
      fields["to"] = xy({f.to.x, f.to.y});
      break;
    }
    case FaultKind::kBattery:
    case FaultKind::kCount: break;
  }
  log(i, "fault_start", std::move(fields));
}

void FaultInjector::end(std::size_t i) {
  const auto& f = scenario_.faults[i];
  State& s = state_[i];
  if (!s.began || s.ended) return;
  s.ended = true;
  nlohmann::ordered_json fields = nlohmann::ordered_json::object();
  switch (f.kind) {
    case FaultKind::kMoteOff:
      reboot(i);
      fields["mote"] = mote_id(f.mote);
      break;
    case FaultKind::kTxPower:
      mote(f.mote).node->set_tx_power_dbm(s.saved_tx_power_dbm);
      fields["mote"] = mote_id(f.mote);
      break;
    case FaultKind::kInterference: fields["frames_lost"] = s.frames_lost; break;
    case FaultKind::kCameraOutage: {
      bool other = false;  // overlapping outages: the camera is back when the last one ends
      for (std::size_t k = 0; k < state_.size(); ++k)
        other = other || (k != i && scenario_.faults[k].kind == FaultKind::kCameraOutage && state_[k].began && !state_[k].ended);
      if (!other) t_.camera->set_outage(false);
      break;
    }
    case FaultKind::kSlipperyFloor: t_.world.remove_slip_patch(s.handle); break;
    case FaultKind::kBlockedPassage: t_.world.remove_blockage(s.handle); break;
    case FaultKind::kKidnap:
    case FaultKind::kObjectMoved:
    case FaultKind::kBattery:
    case FaultKind::kCount: break;
  }
  log(i, "fault_end", std::move(fields));
}

nlohmann::ordered_json FaultInjector::metrics() const {
  nlohmann::ordered_json by_kind = nlohmann::ordered_json::object();
  nlohmann::ordered_json list = nlohmann::ordered_json::array();
  std::size_t began = 0, ended = 0;
  for (std::size_t i = 0; i < scenario_.faults.size(); ++i) {
    const auto& f = scenario_.faults[i];
    const State& s = state_[i];
    const char* kind = scenario::fault_kind_info(f.kind).name;
    auto& k = by_kind[kind];
    if (k.is_null()) k = {{"scheduled", 0}, {"began", 0}, {"ended", 0}};
    k["scheduled"] = k["scheduled"].get<int>() + 1;
    k["began"] = k["began"].get<int>() + (s.began ? 1 : 0);
    k["ended"] = k["ended"].get<int>() + (s.ended ? 1 : 0);
    began += s.began ? 1 : 0;
    ended += s.ended ? 1 : 0;
    nlohmann::ordered_json item{{"kind", kind}};
    if (!f.name.empty()) item["name"] = f.name;
    item["at_s"] = f.at_s;
    item["until_s"] = f.until_s ? nlohmann::ordered_json(*f.until_s) : nlohmann::ordered_json(nullptr);
    item["began"] = s.began;
    item["began_s"] = s.began_s ? nlohmann::ordered_json(*s.began_s) : nlohmann::ordered_json(nullptr);
    item["ended"] = s.ended;
    if (!f.mote.empty()) item["mote"] = f.mote;
    if (!f.object.empty()) item["object"] = f.object;
    if (f.kind == FaultKind::kInterference) item["frames_lost"] = s.frames_lost;
    if (s.recovery) {
      const auto before = s.recovery->error_at_start_m();
      const auto back = s.recovery->recovered_after_s();
      item["pose_error_at_start_m"] = before ? nlohmann::ordered_json(*before) : nlohmann::ordered_json(nullptr);
      item["pose_error_peak_m"] = s.recovery->peak_error_m();
      item["pose_thrown_off"] = s.recovery->thrown_off();
      item["pose_recovered_after_s"] = back ? nlohmann::ordered_json(*back) : nlohmann::ordered_json(nullptr);
    }
    list.push_back(std::move(item));
  }
  return {{"scheduled", scenario_.faults.size()}, {"began", began}, {"ended", ended}, {"by_kind", by_kind},
          {"schedule", list}};
}

}  // namespace smartobj::sim::faults
