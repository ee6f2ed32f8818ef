#include "sim/camera/scene.hpp"

#include <cmath>
#include <stdexcept>
#include <string>

namespace smartobj::sim::camera {
namespace {

void check_texture(const TextureSpec& t, const std::string& where) {
  if (!t.flat && t.image.empty() && t.file.empty() && t.builtin.empty())
    throw std::invalid_argument("scene: " + where + " has no texture (builtin name, file or image)");
}

void check_solid(const Solid& s, const std::string& where) {
  if (!(s.size_x > 0 && s.size_z > 0 && (s.shape == Shape::kCylinder || s.size_y > 0)))
    throw std::invalid_argument("scene: " + where + " needs positive sizes");
  if (s.base_z < 0) throw std::invalid_argument("scene: " + where + " has base_z < 0");
  check_texture(s.texture, where);
}

}  // namespace

void validate(const Scene& scene) {
  if (scene.has_floor) {
    const Floor& f = scene.floor;
    if (!(f.max_x > f.min_x && f.max_y > f.min_y && f.tile_m > 0))
      throw std::invalid_argument("scene: floor needs min < max and tile_m > 0");
    check_texture(f.texture, "floor");
  }
  if (scene.ceiling.enabled && !(scene.ceiling.height > 0))
    throw std::invalid_argument("scene: ceiling height must be > 0");
  for (std::size_t i = 0; i < scene.walls.size(); ++i) {
    const Wall& w = scene.walls[i];
    const std::string where = "wall " + std::to_string(i);
    if (std::hypot(w.b.x - w.a.x, w.b.y - w.a.y) <= 0) throw std::invalid_argument("scene: " + where + " has zero length");
    if (!(w.height > 0 && w.thickness > 0 && w.tile_m > 0))
      throw std::invalid_argument("scene: " + where + " needs height, thickness, tile_m > 0");
    if (!w.glass) {
      check_texture(w.texture, where);
      continue;
    }
    const Glazing& g = w.glazing;
    if (!(g.opacity >= 0 && g.opacity <= 1)) throw std::invalid_argument("scene: " + where + " glass opacity must be in [0, 1]");
    if (!(g.frame_m >= 0 && 2 * g.frame_m < w.height)) throw std::invalid_argument("scene: " + where + " glass frame must be >= 0 and leave a pane");
  }
  for (std::size_t i = 0; i < scene.furniture.size(); ++i)
    check_solid(scene.furniture[i], "furniture " + std::to_string(i) + " '" + scene.furniture[i].name + "'");
  for (std::size_t i = 0; i < scene.objects.size(); ++i)
    check_solid(scene.objects[i], "object " + std::to_string(i) + " '" + scene.objects[i].name + "'");
  if (scene.lighting.lights.size() > 8) throw std::invalid_argument("scene: at most 8 lights");
  if (scene.lighting.ambient < 0 || !(scene.lighting.brightness > 0))
    throw std::invalid_argument("scene: lighting needs ambient >= 0 and brightness > 0");
  for (const Light& l : scene.lighting.lights)
    if (l.intensity < 0 || l.quadratic_attenuation < 0)
      throw std::invalid_argument("scene: light intensity and attenuation must be >= 0");
}

}  // namespace smartobj::sim::camera
