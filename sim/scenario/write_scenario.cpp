#include "sim/scenario/write_scenario.hpp"

#include <charconv>
#include <cmath>
#include <system_error>

#include <yaml-cpp/yaml.h>

#include "sim/scenario/field_yaml.hpp"

namespace smartobj::sim::scenario {

namespace {

// Shortest decimal that parses back to exactly `v` (std::to_chars' guarantee); yaml-cpp's own
// double output uses a fixed precision, which is either lossy or noisy ("0.10000000000000001").
std::string yaml_number(double v) {
  if (v == 0.0) return "0";  // also folds -0 into 0, which the loader cannot tell apart anyway
  char buf[64];
  const auto [end, ec] = std::to_chars(buf, buf + sizeof buf, v);
  if (ec != std::errc()) return "0";  // unreachable for finite doubles: 64 bytes always suffice
  return std::string(buf, end);
}

void point(YAML::Emitter& out, const Point2D& p) {
  out << YAML::Flow << YAML::BeginSeq << yaml_number(p.x) << yaml_number(p.y) << YAML::EndSeq;
}

void points(YAML::Emitter& out, const std::vector<Point2D>& ps) {
  out << YAML::Flow << YAML::BeginSeq;
  for (const Point2D& p : ps) point(out, p);
  out << YAML::EndSeq;
}

void pose(YAML::Emitter& out, const Pose2D& p) {
  out << YAML::Flow << YAML::BeginMap << YAML::Key << "x" << YAML::Value << yaml_number(p.x) << YAML::Key << "y"
      << YAML::Value << yaml_number(p.y) << YAML::Key << "theta" << YAML::Value << yaml_number(p.theta) << YAML::EndMap;
}

void kv(YAML::Emitter& out, const char* key, double v) { out << YAML::Key << key << YAML::Value << yaml_number(v); }
void kv(YAML::Emitter& out, const char* key, bool v) {
  out << YAML::Key << key << YAML::Value << YAML::TrueFalseBool << YAML::LowerCase << v;
}
void kv(YAML::Emitter& out, const char* key, std::int64_t v) {
  out << YAML::Key << key << YAML::Value << std::to_string(v);
}
// User text (names, files) always double-quoted: a name such as "null", "true" or "1e3" must stay a string.
void kv(YAML::Emitter& out, const char* key, const std::string& v) {
  out << YAML::Key << key << YAML::Value << YAML::DoubleQuoted << v;
}

void write_world(YAML::Emitter& out, const Scenario& s) {
  out << YAML::Key << "world" << YAML::Value << YAML::BeginMap;
  out << YAML::Key << "bounds" << YAML::Value << YAML::Flow << YAML::BeginMap;
  out << YAML::Key << "min" << YAML::Value;
  point(out, s.bounds.min);
  out << YAML::Key << "max" << YAML::Value;
  point(out, s.bounds.max);
  out << YAML::EndMap;

  // All materials, the built-in ones too: a later change of a built-in value must not change this run.
  out << YAML::Key << "materials" << YAML::Value << YAML::BeginMap;
  for (const auto& [name, m] : s.materials) {
    out << YAML::Key << YAML::DoubleQuoted << name << YAML::Value << YAML::Flow << YAML::BeginMap;
    kv(out, "loss_db", m.loss_db);
    out << YAML::EndMap;
  }
  out << YAML::EndMap;

  out << YAML::Key << "lighting" << YAML::Value << YAML::BeginMap;
  kv(out, "ambient", s.lighting.ambient);
  kv(out, "brightness", s.lighting.brightness);
  if (!s.lighting.lights.empty()) {
    out << YAML::Key << "lights" << YAML::Value << YAML::BeginSeq;
    for (const auto& l : s.lighting.lights) {
      out << YAML::Flow << YAML::BeginMap;
      kv(out, "type", std::string(l.type == camera::Light::Type::kPoint ? "point" : "directional"));
      out << YAML::Key << "position" << YAML::Value << YAML::Flow << YAML::BeginSeq << yaml_number(l.x) << yaml_number(l.y)
          << yaml_number(l.z) << YAML::EndSeq;
      kv(out, "intensity", l.intensity);
      out << YAML::EndMap;
    }
    out << YAML::EndSeq;
  }
  out << YAML::EndMap;

  out << YAML::Key << "walls" << YAML::Value << YAML::BeginSeq;
  for (const Wall& w : s.walls) {
    out << YAML::Flow << YAML::BeginMap << YAML::Key << (w.closed ? "polygon" : "points") << YAML::Value;
    points(out, w.points);
    kv(out, "material", w.material);
    kv(out, "thickness_m", w.thickness_m);
    kv(out, "height_m", w.height_m);
    out << YAML::EndMap;
  }
  out << YAML::EndSeq;

  out << YAML::Key << "furniture" << YAML::Value << YAML::BeginSeq;
  for (const Furniture& f : s.furniture) {
    out << YAML::Flow << YAML::BeginMap;
    kv(out, "name", f.name);
    out << YAML::Key << "pose" << YAML::Value;
    pose(out, f.pose);
    out << YAML::Key << "size_m" << YAML::Value;
    point(out, {f.size_x_m, f.size_y_m});
    kv(out, "height_m", f.height_m);
    if (!f.texture_file.empty()) kv(out, "texture_file", f.texture_file);
    else kv(out, "texture", f.texture);
    if (f.texture_variant != 0) kv(out, "texture_variant", static_cast<std::int64_t>(f.texture_variant));
    out << YAML::EndMap;
  }
  out << YAML::EndSeq;
  out << YAML::EndMap;
}

void write_objects(YAML::Emitter& out, const Scenario& s) {
  out << YAML::Key << "objects" << YAML::Value << YAML::BeginSeq;
  for (const SceneObject& o : s.objects) {
    out << YAML::Flow << YAML::BeginMap;
    kv(out, "name", o.name);
    if (o.mote_id) kv(out, "mote_id", static_cast<std::int64_t>(*o.mote_id));
    out << YAML::Key << "pose" << YAML::Value;
    pose(out, o.pose);
    kv(out, "base_z_m", o.base_z_m);
    if (o.shape == Shape::kCylinder) {
      out << YAML::Key << "shape" << YAML::Value << "cylinder";
      kv(out, "diameter_m", o.size_x_m);
    } else {
      out << YAML::Key << "shape" << YAML::Value << "box";
      out << YAML::Key << "size_m" << YAML::Value;
      point(out, {o.size_x_m, o.size_y_m});
    }
    kv(out, "height_m", o.height_m);
    if (!o.texture_file.empty()) kv(out, "texture_file", o.texture_file);
    else kv(out, "texture", o.texture);
    if (o.texture_variant != 0) kv(out, "texture_variant", static_cast<std::int64_t>(o.texture_variant));
    if (o.descriptor_method) kv(out, "descriptor_method", std::string(core::vision::method_name(*o.descriptor_method)));
    out << YAML::EndMap;
  }
  out << YAML::EndSeq;
}

void mount(YAML::Emitter& out, const char* key, const Mount& m) {
  out << YAML::Key << key << YAML::Value << YAML::Flow << YAML::BeginMap;
  kv(out, "x_m", m.x_m);
  kv(out, "y_m", m.y_m);
  kv(out, "z_m", m.z_m);
  kv(out, "yaw", m.yaw);
  kv(out, "pitch", m.pitch);
  out << YAML::EndMap;
}

void write_robot(YAML::Emitter& out, const Robot& r) {
  out << YAML::Key << "robot" << YAML::Value << YAML::BeginMap;
  out << YAML::Key << "start" << YAML::Value;
  pose(out, r.start);
  kv(out, "wheel_base_m", r.wheel_base_m);
  kv(out, "wheel_radius_m", r.wheel_radius_m);
  kv(out, "body_length_m", r.body_length_m);
  kv(out, "body_width_m", r.body_width_m);
  kv(out, "mass_kg", r.mass_kg);
  kv(out, "max_wheel_speed_mps", r.max_wheel_speed_mps);
  kv(out, "max_wheel_accel_mps2", r.max_wheel_accel_mps2);
  kv(out, "encoder_ticks_per_rev", static_cast<std::int64_t>(r.encoder_ticks_per_rev));
  out << YAML::Key << "odometry_error" << YAML::Value << YAML::BeginMap;
  kv(out, "left_radius_scale", r.odometry_error.left_radius_scale);
  kv(out, "right_radius_scale", r.odometry_error.right_radius_scale);
  kv(out, "wheel_base_scale", r.odometry_error.wheel_base_scale);
  kv(out, "wheel_sigma_per_sqrt_m", r.odometry_error.wheel_sigma_per_sqrt_m);
  out << YAML::EndMap;
  mount(out, "camera_mount", r.camera_mount);
  mount(out, "mote_mount", r.mote_mount);
  out << YAML::EndMap;
}

void write_route(YAML::Emitter& out, const Route& r) {
  // The loader requires at least one waypoint, so a scenario without a route is written without one.
  if (r.waypoints.empty()) return;
  out << YAML::Key << "route" << YAML::Value << YAML::BeginMap;
  out << YAML::Key << "waypoints" << YAML::Value << YAML::BeginSeq;
  for (const Point2D& p : r.waypoints) point(out, p);
  out << YAML::EndSeq;
  write_fields(out, r);
  out << YAML::EndMap;
}

void write_run(YAML::Emitter& out, const Run& r, std::uint64_t seed) {
  out << YAML::Key << "run" << YAML::Value << YAML::BeginMap;
  kv(out, "duration_s", r.duration_s);
  kv(out, "physics_step_s", r.physics_step_s);
  kv(out, "odometry_rate_hz", r.odometry_rate_hz);
  kv(out, "controller_rate_hz", r.controller_rate_hz);
  out << YAML::Key << "seed" << YAML::Value << std::to_string(seed);
  out << YAML::Key << "outputs" << YAML::Value << YAML::BeginMap;
  write_fields(out, r.outputs);
  out << YAML::EndMap;
  out << YAML::EndMap;
}

void write_radio(YAML::Emitter& out, const radio::RadioConfig& r) {
  out << YAML::Key << "radio" << YAML::Value << YAML::BeginMap;
  out << YAML::Key << "channel" << YAML::Value << YAML::BeginMap;
  kv(out, "reference_power_dbm", r.channel.reference_power_dbm);
  kv(out, "reference_distance_m", r.channel.reference_distance_m);
  kv(out, "path_loss_exponent", r.channel.path_loss_exponent);
  kv(out, "min_distance_m", r.channel.min_distance_m);
  kv(out, "shadowing_sigma_db", r.channel.shadowing_sigma_db);
  kv(out, "decorrelation_distance_m", r.channel.decorrelation_distance_m);
  kv(out, "fading_enabled", r.channel.fading_enabled);
  kv(out, "fading_rayleigh", r.channel.fading_rayleigh);
  kv(out, "fading_k_db", r.channel.fading_k_db);
  kv(out, "device_gain_sigma_db", r.channel.device_gain_sigma_db);
  out << YAML::EndMap;
  out << YAML::Key << "phy" << YAML::Value << YAML::BeginMap;
  kv(out, "noise_floor_dbm", r.phy.noise_floor_dbm);
  kv(out, "sensitivity_dbm", r.phy.sensitivity_dbm);
  kv(out, "cca_threshold_dbm", r.phy.cca_threshold_dbm);
  kv(out, "tx_power_dbm", r.phy.tx_power_dbm);
  kv(out, "rssi_offset_dbm", r.phy.rssi_offset_dbm);
  kv(out, "rssi_register_min", static_cast<std::int64_t>(r.phy.rssi_register_min));
  kv(out, "rssi_register_max", static_cast<std::int64_t>(r.phy.rssi_register_max));
  kv(out, "payload_bytes", static_cast<std::int64_t>(r.phy.payload_bytes));
  out << YAML::EndMap;
  out << YAML::Key << "mac" << YAML::Value << YAML::BeginMap;
  kv(out, "min_be", static_cast<std::int64_t>(r.mac.min_be));
  kv(out, "max_be", static_cast<std::int64_t>(r.mac.max_be));
  kv(out, "max_csma_backoffs", static_cast<std::int64_t>(r.mac.max_csma_backoffs));
  kv(out, "tx_queue_capacity", static_cast<std::int64_t>(r.mac.tx_queue_capacity));
  out << YAML::EndMap;
  out << YAML::Key << "energy" << YAML::Value << YAML::BeginMap;
  kv(out, "supply_v", r.energy.supply_v);
  kv(out, "rx_ma", r.energy.rx_ma);
  kv(out, "idle_ma", r.energy.idle_ma);
  kv(out, "sleep_ma", r.energy.sleep_ma);
  out << YAML::EndMap;
  out << YAML::Key << "ranging" << YAML::Value << YAML::BeginMap;
  write_fields(out, r.ranging);
  out << YAML::EndMap;
  out << YAML::EndMap;
}

void write_slam(YAML::Emitter& out, const Slam& sl) {
  out << YAML::Key << "slam" << YAML::Value << YAML::BeginMap;
  write_fields(out, sl);
  out << YAML::EndMap;
}

void write_discovery(YAML::Emitter& out, const core::robot::DiscoveryConfig& d) {
  out << YAML::Key << "discovery" << YAML::Value << YAML::BeginMap;
  write_fields(out, d);
  out << YAML::EndMap;
}

void write_camera(YAML::Emitter& out, const camera::CameraConfig& c) {
  out << YAML::Key << "camera" << YAML::Value << YAML::BeginMap;
  kv(out, "width", static_cast<std::int64_t>(c.width));
  kv(out, "height", static_cast<std::int64_t>(c.height));
  kv(out, "hfov_deg", c.hfov_deg);
  kv(out, "k1", c.k1);
  kv(out, "k2", c.k2);
  kv(out, "frame_rate_hz", c.frame_rate_hz);
  out << YAML::Key << "exposure" << YAML::Value << YAML::BeginMap;
  kv(out, "mode", std::string(c.exposure.mode == camera::ExposurePolicy::Mode::kAuto ? "auto" : "fixed"));
  kv(out, "exposure_ms", c.exposure.fixed_exposure_ms);
  kv(out, "gain", c.exposure.fixed_gain);
  kv(out, "max_exposure_ms", c.exposure.max_exposure_ms);
  kv(out, "max_gain", c.exposure.max_gain);
  out << YAML::EndMap;
  out << YAML::Key << "sensor" << YAML::Value << YAML::BeginMap;
  kv(out, "full_well_e", c.sensor.full_well_e);
  kv(out, "read_noise_e", c.sensor.read_noise_e);
  kv(out, "gamma", c.sensor.gamma);
  kv(out, "noise", c.sensor.noise);
  out << YAML::EndMap;
  out << YAML::Key << "blur" << YAML::Value << YAML::BeginMap;
  kv(out, "max_subframes", static_cast<std::int64_t>(c.blur.max_subframes));
  kv(out, "max_px_per_subframe", c.blur.max_px_per_subframe);
  out << YAML::EndMap;
  out << YAML::EndMap;
}

void write_mission(YAML::Emitter& out, const Mission& m) {
  out << YAML::Key << "mission" << YAML::Value << YAML::BeginMap;
  write_fields(out, m);
  out << YAML::EndMap;
}

// Only the keys each kind takes, so the resolved file loads back as the same schedule.
void write_faults(YAML::Emitter& out, const std::vector<Fault>& faults) {
  out << YAML::Key << "faults" << YAML::Value << YAML::BeginSeq;
  for (const Fault& f : faults) {
    const FaultKindInfo& info = fault_kind_info(f.kind);
    out << YAML::BeginMap;
    out << YAML::Key << "kind" << YAML::Value << info.name;
    if (!f.name.empty()) kv(out, "name", f.name);
    kv(out, "at_s", f.at_s);
    if (f.until_s) kv(out, "until_s", *f.until_s);
    auto keys = info.required;
    for (FaultKey k : info.optional)
      if (k != FaultKey::kArea || f.area) keys.push_back(k);
    for (FaultKey k : keys) {
      const char* name = fault_key_name(k);
      switch (k) {
        case FaultKey::kMote: kv(out, name, f.mote); break;
        case FaultKey::kObject: kv(out, name, f.object); break;
        case FaultKey::kTxPowerDbm: kv(out, name, f.tx_power_dbm); break;
        case FaultKey::kLossRate: kv(out, name, f.loss_rate); break;
        case FaultKey::kSlip: kv(out, name, f.slip); break;
        case FaultKey::kCapacityJ: kv(out, name, f.capacity_j); break;
        case FaultKey::kTo:
          out << YAML::Key << name << YAML::Value;
          pose(out, f.to);
          break;
        case FaultKey::kArea:
          out << YAML::Key << name << YAML::Value << YAML::Flow << YAML::BeginMap << YAML::Key << "min" << YAML::Value;
          point(out, f.area->min);
          out << YAML::Key << "max" << YAML::Value;
          point(out, f.area->max);
          out << YAML::EndMap;
          break;
      }
    }
    out << YAML::EndMap;
  }
  out << YAML::EndSeq;
}

}  // namespace

std::string write_scenario_yaml(const Scenario& s, const WriteInfo& info) {
  YAML::Emitter out;
  out.SetIndent(2);
  out << YAML::Comment("Resolved scenario: every value as the run used it (SI units, angles in radians).");
  out << YAML::Newline;
  out << YAML::Comment("program: " + info.program_version);
  out << YAML::Newline;
  out << YAML::Comment("seed: " + std::to_string(info.seed));
  out << YAML::Newline;
  out << YAML::BeginMap;
  kv(out, "name", s.name);
  write_world(out, s);
  write_objects(out, s);
  write_robot(out, s.robot);
  write_route(out, s.route);
  write_run(out, s.run, info.seed);
  write_radio(out, s.radio);
  write_discovery(out, s.discovery);
  write_slam(out, s.slam);
  write_camera(out, s.camera);
  if (s.mission) write_mission(out, *s.mission);
  if (!s.faults.empty()) write_faults(out, s.faults);
  out << YAML::EndMap;
  return std::string(out.c_str()) + "\n";
}

}  // namespace smartobj::sim::scenario
