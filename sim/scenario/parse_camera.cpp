// The `camera:` section (sim::camera::CameraConfig) and `world.lighting` (sim::camera::Lighting). The
// camera's mount comes from robot.camera_mount, so it is not repeated here.
#include "core/common/quoted_value.hpp"
#include "sim/camera/camera_config.hpp"
#include "sim/camera/scene.hpp"
#include "sim/scenario/parse_helpers.hpp"
#include "sim/scenario/section_parsers.hpp"
#include "sim/scenario/size_limits.hpp"

namespace smartobj::sim::scenario {

void parse_camera(const YAML::Node& node, const ParseContext& ctx, camera::CameraConfig& c) {
  MapReader map(node, "camera", ctx.file);
  c.width = static_cast<int>(map.integer("width", c.width, Range{16, 4096}));
  c.height = static_cast<int>(map.integer("height", c.height, Range{16, 4096}));
  if (static_cast<long>(c.width) * c.height > kMaxCameraPixels)
    throw ScenarioError(map.has("width") ? map.location_of("width") : map.location_of("height"),
                        "camera: " + std::to_string(c.width) + " x " + std::to_string(c.height) + " = " +
                            std::to_string(static_cast<long>(c.width) * c.height) + " pixels, more than the " +
                            std::to_string(kMaxCameraPixels) +
                            " (1920 x 1080) a run can render and describe in useful time: every reference view and "
                            "mission frame is rendered in software at this size");
  c.hfov_deg = map.number("hfov_deg", c.hfov_deg, Range{10.0, 170.0});
  c.k1 = map.number("k1", c.k1, Range{-1.0, 1.0});
  c.k2 = map.number("k2", c.k2, Range{-1.0, 1.0});
  c.frame_rate_hz = map.number("frame_rate_hz", c.frame_rate_hz, Range{0.1, 240.0});
  if (const YAML::Node e = map.child("exposure")) {
    MapReader ex(e, "camera.exposure", ctx.file);
    const std::string mode = ex.string("mode", c.exposure.mode == camera::ExposurePolicy::Mode::kAuto ? "auto" : "fixed");
    if (mode == "auto") c.exposure.mode = camera::ExposurePolicy::Mode::kAuto;
    else if (mode == "fixed") c.exposure.mode = camera::ExposurePolicy::Mode::kFixed;
    else throw ScenarioError(ex.location_of("mode"), "camera.exposure.mode: expected 'auto' or 'fixed', got " + core::common::quoted_value(mode));
    c.exposure.fixed_exposure_ms = ex.number("exposure_ms", c.exposure.fixed_exposure_ms, camera::kExposureRangeMs);
    c.exposure.fixed_gain = ex.number("gain", c.exposure.fixed_gain, Range{0.1, 64.0});
    c.exposure.max_exposure_ms = ex.number("max_exposure_ms", c.exposure.max_exposure_ms, camera::kExposureRangeMs);
    c.exposure.max_gain = ex.number("max_gain", c.exposure.max_gain, Range{1.0, 64.0});
    ex.finish();
  }
  if (const YAML::Node s = map.child("sensor")) {
    MapReader se(s, "camera.sensor", ctx.file);
    c.sensor.full_well_e = se.number("full_well_e", c.sensor.full_well_e, Range{100.0, 1e6});
    c.sensor.read_noise_e = se.number("read_noise_e", c.sensor.read_noise_e, Range{0.0, 1000.0});
    c.sensor.gamma = se.number("gamma", c.sensor.gamma, Range{1.0, 3.0});
    c.sensor.noise = se.boolean("noise", c.sensor.noise);
    se.finish();
  }
  if (const YAML::Node b = map.child("blur")) {
    MapReader bl(b, "camera.blur", ctx.file);
    c.blur.max_subframes = static_cast<int>(bl.integer("max_subframes", c.blur.max_subframes, Range{1, 64}));
    c.blur.max_px_per_subframe = bl.number("max_px_per_subframe", c.blur.max_px_per_subframe, Range{0.1, 100.0});
    bl.finish();
  }
  map.finish();
  try {
    camera::validate(c);
  } catch (const std::invalid_argument& e) {
    throw ScenarioError(map.location(), std::string("camera: ") + e.what());
  }
}

void parse_lighting(const YAML::Node& node, const ParseContext& ctx, camera::Lighting& l) {
  MapReader map(node, "world.lighting", ctx.file);
  l.ambient = map.number("ambient", l.ambient, Range{0.0, 1.0});
  l.brightness = map.number("brightness", l.brightness, Range{0.001, 100.0});
  if (const YAML::Node lights = map.child("lights")) {
    expect_sequence(lights, "world.lighting.lights", ctx.file);
    if (lights.size() > 8) fail_at(lights, ctx.file, "world.lighting.lights: at most 8 lights");
    l.lights.clear();
    for (std::size_t i = 0; i < lights.size(); ++i) {
      const std::string what = "world.lighting.lights[" + std::to_string(i) + "]";
      MapReader lm(lights[i], what, ctx.file);
      camera::Light light;
      const std::string type = lm.string("type", "point");
      if (type == "point") light.type = camera::Light::Type::kPoint;
      else if (type == "directional") light.type = camera::Light::Type::kDirectional;
      else throw ScenarioError(lm.location_of("type"), what + ".type: expected 'point' or 'directional', got " + core::common::quoted_value(type));
      const YAML::Node at = lm.required_child("position");
      if (!at.IsSequence() || at.size() != 3) fail_at(at, ctx.file, what + ".position: expected [x, y, z]");
      light.x = to_number(at[0], what + ".position[0]", ctx.file);
      light.y = to_number(at[1], what + ".position[1]", ctx.file);
      light.z = to_number(at[2], what + ".position[2]", ctx.file);
      light.intensity = lm.number("intensity", light.intensity, Range{0.0, 1.0});
      lm.finish();
      l.lights.push_back(light);
    }
  }
  map.finish();
}

}  // namespace smartobj::sim::scenario
