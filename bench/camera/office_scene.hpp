#pragma once
// An office-like scene for the camera benchmark: a 10 x 8 m room with a partition, 10 pieces of
// furniture, 20 objects (12 smart types, look-alikes, dummies), three ceiling lamps.
#include <string>

#include "sim/camera/scene.hpp"
#include "sim/textures/texture_catalog.hpp"

namespace smartobj::bench::camera {

inline sim::camera::Scene office_scene() {
  using namespace sim::camera;
  Scene s;
  s.floor = {-1, -4, 9, 4, 1.0, TextureSpec::named("floor_tiles")};
  s.ceiling = {true, 2.6, TextureSpec::named("wall_paint")};
  const double h = 2.6;
  const auto wall = [h](core::common::Point2D a, core::common::Point2D b, const char* texture) {
    Wall w;
    w.a = a;
    w.b = b;
    w.height = h;
    w.texture = TextureSpec::named(texture);
    return w;
  };
  s.walls = {wall({-1, -4}, {9, -4}, "wall_paint"), wall({9, -4}, {9, 4}, "wall_brick"), wall({9, 4}, {-1, 4}, "wall_paint"),
             wall({-1, 4}, {-1, -4}, "wall_paint"), wall({4, 4}, {4, 1}, "wall_brick")};
  const char* materials[] = {"wood", "metal", "fabric", "wood", "plain_plastic"};
  for (int i = 0; i < 10; ++i) {  // desks, shelves, cabinets along the walls and in the middle
    Solid f;
    f.name = "furniture_" + std::to_string(i);
    f.pose = {0.5 + 0.8 * i, (i % 2 ? 3.2 : -3.2), 0.0};
    f.size_x = 0.7 + 0.1 * (i % 3);
    f.size_y = 0.6;
    f.size_z = 0.7 + 0.4 * (i % 2);
    f.texture = TextureSpec::named(materials[i % 5]);
    s.furniture.push_back(f);
  }
  const auto smart = sim::textures::builtin_texture_names();  // smart types first, then look-alikes
  const char* dummies[] = {"cardboard", "paper_stack", "plain_plastic", "metal"};
  for (int i = 0; i < 20; ++i) {
    Solid o;
    o.name = "object_" + std::to_string(i);
    o.shape = i % 3 == 0 ? Shape::kCylinder : Shape::kBox;
    o.pose = {1.0 + 0.37 * i, (i % 2 ? 1.0 : -1.0) * (0.5 + 0.1 * (i % 5)), 0.4 * i};
    o.size_x = 0.15 + 0.02 * (i % 4);
    o.size_y = 0.12 + 0.03 * (i % 3);
    o.size_z = 0.12 + 0.04 * (i % 5);
    o.texture = TextureSpec::named(i < 16 ? smart[i] : dummies[i - 16]);
    s.objects.push_back(o);
  }
  for (int i = 0; i < 3; ++i) s.lighting.lights.push_back({Light::Type::kPoint, 1.0 + 3.0 * i, 0.0, 2.5, 0.35, 0.05});
  s.lighting.ambient = 0.4;
  return s;
}

}  // namespace smartobj::bench::camera
