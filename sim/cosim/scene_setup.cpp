#include "sim/cosim/scene_setup.hpp"

#include <algorithm>
#include <cmath>

namespace smartobj::sim::cosim {

namespace {

// The variant is the built-in texture's seed (sim::textures::make_texture(name, seed)).
camera::TextureSpec texture_of(const std::string& name, const std::string& file, int variant) {
  return file.empty() ? camera::TextureSpec::named(name, static_cast<std::uint64_t>(variant))
                      : camera::TextureSpec::from_file(file);
}

// Without lights in the scenario, ceiling lights on a grid of about 4 m over the bounds (at most 8, the
// fixed-function pipeline's limit), as in an office.
std::vector<camera::Light> default_lights(const scenario::Bounds& b) {
  const double w = b.max.x - b.min.x, h = b.max.y - b.min.y;
  int nx = std::max(1, static_cast<int>(std::lround(w / 4.0)));
  int ny = std::max(1, static_cast<int>(std::lround(h / 4.0)));
  while (nx * ny > 8) (nx >= ny ? nx : ny) -= 1;
  std::vector<camera::Light> lights;
  for (int i = 0; i < nx; ++i)
    for (int j = 0; j < ny; ++j) {
      camera::Light l;
      l.type = camera::Light::Type::kPoint;
      l.x = b.min.x + w * (i + 0.5) / nx;
      l.y = b.min.y + h * (j + 0.5) / ny;
      l.z = 2.4;
      l.intensity = 0.5;
      lights.push_back(l);
    }
  return lights;
}

}  // namespace

camera::Scene scene_from_scenario(const scenario::Scenario& s) {
  camera::Scene scene;
  scene.floor.min_x = s.bounds.min.x;
  scene.floor.min_y = s.bounds.min.y;
  scene.floor.max_x = s.bounds.max.x;
  scene.floor.max_y = s.bounds.max.y;
  for (const auto& w : s.walls) {
    const std::size_t n = w.closed ? w.points.size() : w.points.size() - 1;
    for (std::size_t k = 0; k < n; ++k) {
      camera::Wall cw;
      cw.a = w.points[k];
      cw.b = w.points[(k + 1) % w.points.size()];
      cw.height = w.height_m;
      cw.thickness = w.thickness_m;
      cw.texture = w.material == "brick" ? camera::TextureSpec::named("wall_brick") : camera::TextureSpec::named("wall_paint");
      // Glass keeps its radio loss (radio_setup) and is see-through for the camera.
      cw.glass = w.material == "glass";
      scene.walls.push_back(std::move(cw));
    }
  }
  for (const auto& f : s.furniture) {
    camera::Solid solid;
    solid.name = f.name;
    solid.shape = camera::Shape::kBox;
    solid.pose = f.pose;
    solid.size_x = f.size_x_m;
    solid.size_y = f.size_y_m;
    solid.size_z = f.height_m;
    solid.texture = texture_of(f.texture, f.texture_file, f.texture_variant);
    scene.furniture.push_back(std::move(solid));
  }
  for (const auto& o : s.objects) {
    camera::Solid solid;
    solid.name = o.name;
    solid.shape = o.shape == scenario::Shape::kCylinder ? camera::Shape::kCylinder : camera::Shape::kBox;
    solid.pose = o.pose;
    solid.base_z = o.base_z_m;
    solid.size_x = o.size_x_m;
    solid.size_y = o.size_y_m;
    solid.size_z = o.height_m;
    solid.texture = texture_of(o.texture, o.texture_file, o.texture_variant);
    scene.objects.push_back(std::move(solid));
  }
  scene.lighting = s.lighting;
  if (scene.lighting.lights.empty()) scene.lighting.lights = default_lights(s.bounds);
  return scene;
}

camera::CameraConfig camera_config(const scenario::Scenario& s) {
  camera::CameraConfig c = s.camera;
  const scenario::Mount& m = s.robot.camera_mount;
  c.mount.x = m.x_m;
  c.mount.y = m.y_m;
  c.mount.height = m.z_m;
  c.mount.pitch = m.pitch;
  c.mount.yaw = m.yaw;
  return c;
}

}  // namespace smartobj::sim::cosim
