// The fault schedule against the scenario it runs in: what a fault names must exist, where it acts must be inside
// the building, and when it acts inside the run.
#include <cstdio>

#include "core/common/did_you_mean.hpp"
#include "core/common/quoted_value.hpp"
#include "sim/scenario/bounds_text.hpp"
#include "sim/scenario/footprint.hpp"
#include "sim/scenario/point_text.hpp"
#include "sim/scenario/section_parsers.hpp"

namespace smartobj::sim::scenario {

namespace {

bool within_bounds(const Bounds& b, Point2D p) { return p.x >= b.min.x && p.x <= b.max.x && p.y >= b.min.y && p.y <= b.max.y; }

// Shortest exact form: a time just past the run's end must not print as the end itself.
std::string seconds(double v) { return core::config::exact_number(v) + " s"; }

void check_name(const Fault& f, const std::string& what, const std::string& key, const std::string& name,
                const std::vector<std::string>& names, const char* noun) {
  for (const auto& n : names)
    if (n == name) return;
  std::string message = what + "." + key + ": " + core::common::quoted_value(name) + " is not the name of " + noun;
  if (const auto m = core::common::closest_match(name, names)) message += " (did you mean '" + *m + "'?)";
  throw ScenarioError(f.where_of(key), message);
}

}  // namespace

void check_faults(const Scenario& s) {
  std::vector<std::string> smart, all;
  for (const auto& o : s.objects) {
    all.push_back(o.name);
    if (o.is_smart()) smart.push_back(o.name);
  }
  const double end_s = s.run.duration_s;
  for (std::size_t i = 0; i < s.faults.size(); ++i) {
    const Fault& f = s.faults[i];
    const std::string what = "faults[" + std::to_string(i) + "]";
    if (f.at_s >= end_s)
      throw ScenarioError(f.where_of("at_s"), what + ".at_s: " + seconds(f.at_s) + " is not before the run's end (run.duration_s " +
                                                  seconds(end_s) + ")");
    if (f.until_s && *f.until_s > end_s) {
      const std::string key = f.key_where.count("until_s") ? "until_s" : "duration_s";
      throw ScenarioError(f.where_of(key), what + "." + key + ": the fault would end at " + seconds(*f.until_s) +
                                               ", after the run's end (run.duration_s " + seconds(end_s) +
                                               "); leave the end out for a fault that lasts to the end");
    }
    const FaultKindInfo& info = fault_kind_info(f.kind);
    auto takes = [&](FaultKey k) {
      for (FaultKey r : info.required) if (r == k) return true;
      for (FaultKey o : info.optional) if (o == k) return true;
      return false;
    };
    if (takes(FaultKey::kMote)) check_name(f, what, "mote", f.mote, smart, "a smart object (one with a mote_id)");
    if (f.kind == FaultKind::kCameraOutage && !s.mission)
      throw ScenarioError(f.where_of("kind"), what + ": camera_outage needs a mission (only a mission has a camera)");
    // A mote's power is switched by one fault at a time: a reboot under another outage or a battery's death
    // would have to guess which state wins.
    if (f.kind == FaultKind::kMoteOff || f.kind == FaultKind::kBattery)
      for (std::size_t j = 0; j < i; ++j) {
        const Fault& g = s.faults[j];
        if ((g.kind != FaultKind::kMoteOff && g.kind != FaultKind::kBattery) || g.mote != f.mote) continue;
        const double f_end = f.until_s.value_or(end_s), g_end = g.until_s.value_or(end_s);
        if (f.at_s < g_end && g.at_s < f_end)
          throw ScenarioError(f.where_of("at_s"), what + ": overlaps faults[" + std::to_string(j) + "] on mote '" + f.mote +
                                                      "' (mote_off and battery faults of one mote must not overlap in time)");
      }
    if (takes(FaultKey::kObject)) check_name(f, what, "object", f.object, all, "an object");
    if (f.area && !(within_bounds(s.bounds, f.area->min) && within_bounds(s.bounds, f.area->max)))
      throw ScenarioError(f.where_of("area"), what + ".area: " + point_text(f.area->min) + " .. " +
                                                  point_text(f.area->max) + " reaches " + outside_bounds_text(s.bounds));
    if (f.kind == FaultKind::kKidnap && !within_bounds(s.bounds, {f.to.x, f.to.y}))
      throw ScenarioError(f.where_of("to"), what + ".to: " + point_text(f.to.x, f.to.y) + " is " + outside_bounds_text(s.bounds));
    if (f.kind == FaultKind::kKidnap)
      check_body_clear(s, f.to, f.where_of("to"), what + ".to: " + point_text(f.to.x, f.to.y));
    if (f.kind == FaultKind::kObjectMoved) {
      if (!within_bounds(s.bounds, {f.to.x, f.to.y}))
        throw ScenarioError(f.where_of("to"), what + ".to: " + point_text(f.to.x, f.to.y) + " is " + outside_bounds_text(s.bounds));
      for (const auto& o : s.objects)
        if (o.name == f.object) {
          SceneObject moved = o;
          moved.pose = f.to;
          for (std::size_t w = 0; w < s.walls.size(); ++w)
            for (const Footprint& segment : wall_footprints(s.walls[w]))
              if (overlap_depth(footprint_of(moved), segment) > 0.01)
                throw ScenarioError(f.where_of("to"), what + ".to: " + point_text(f.to.x, f.to.y) +
                                                          " puts " + core::common::quoted_value(o.name) + " inside world.walls[" + std::to_string(w) + "]");
        }
    }
  }
}

}  // namespace smartobj::sim::scenario
