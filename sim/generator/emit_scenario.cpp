#include "sim/generator/emit_scenario.hpp"

#include <cmath>
#include <cstdio>
#include <numbers>
#include <sstream>

namespace smartobj::sim::generator {

namespace {

std::string point(Point2D p) { return "[" + number(p.x) + ", " + number(p.y) + "]"; }

std::string pose(Point2D c) { return "{x: " + number(c.x) + ", y: " + number(c.y) + "}"; }

// Dim: ceiling lights on a grid of about 4 m (at most 8, the renderer's limit) at under half the default
// intensity, little ambient light and 0.15 of the photometric scale (longer exposures, more gain, more noise).
void dim_lighting(std::ostringstream& out, const Building& b) {
  int nx = std::max(1, static_cast<int>(std::lround(b.bounds.width() / 4.0)));
  int ny = std::max(1, static_cast<int>(std::lround(b.bounds.depth() / 4.0)));
  while (nx * ny > 8) (nx >= ny ? nx : ny) -= 1;
  out << "  lighting:\n    ambient: 0.2\n    brightness: 0.15\n    lights:\n";
  for (int j = 0; j < ny; ++j)
    for (int i = 0; i < nx; ++i)
      out << "      - {type: point, position: [" << number(b.bounds.x0 + (i + 0.5) * b.bounds.width() / nx) << ", "
          << number(b.bounds.y0 + (j + 0.5) * b.bounds.depth() / ny) << ", 2.4], intensity: 0.2}\n";
}

}  // namespace

std::string number(double v) {
  char buf[64];
  // Millimetres: the centre of a centimetre rectangle is exact, so the file holds the checked geometry.
  const double mm = std::round(v * 1000.0) / 1000.0;
  std::snprintf(buf, sizeof buf, "%.3f", mm == 0.0 ? 0.0 : mm);
  std::string s = buf;
  while (s.back() == '0') s.pop_back();
  if (s.back() == '.') s.pop_back();
  return s;
}

std::string emit_scenario(const Building& b, const GeneratorConfig& c, const std::string& header) {
  std::ostringstream out;
  out << header;
  out << "name: generated_seed" << c.seed << "\n\nworld:\n";
  out << "  bounds: {min: " << point({b.bounds.x0, b.bounds.y0}) << ", max: " << point({b.bounds.x1, b.bounds.y1}) << "}\n";
  out << "  walls:\n";
  // The outer wall is the first four segments, emitted as one closed polygon.
  out << "    - {polygon: [" << point(b.walls[0].a) << ", " << point(b.walls[1].a) << ", " << point(b.walls[2].a) << ", "
      << point(b.walls[3].a) << "], material: " << b.walls[0].material << ", thickness_m: " << number(b.walls[0].thickness_m)
      << "}\n";
  for (std::size_t i = 4; i < b.walls.size(); ++i)
    out << "    - {points: [" << point(b.walls[i].a) << ", " << point(b.walls[i].b) << "], material: " << b.walls[i].material
        << ", thickness_m: " << number(b.walls[i].thickness_m) << "}\n";
  if (c.lighting == LightingLevel::kDim) dim_lighting(out, b);
  if (!b.furniture.empty()) out << "  furniture:\n";
  for (const Piece& f : b.furniture)
    out << "    - {name: " << f.name << ", pose: " << pose(f.footprint.centre()) << ", size_m: ["
        << number(f.footprint.width()) << ", " << number(f.footprint.depth()) << "], height_m: " << number(f.height_m)
        << ", texture: " << f.texture << "}\n";
  out << "\nobjects:\n";
  for (const Item& o : b.objects) {
    out << "  - {name: " << o.name;
    if (o.mote_id > 0) out << ", mote_id: " << o.mote_id;
    out << ", pose: " << pose(o.footprint.centre());
    if (o.base_z_m > 0) out << ", base_z_m: " << number(o.base_z_m);
    if (o.cylinder) out << ", shape: cylinder, diameter_m: " << number(o.footprint.width());
    else out << ", shape: box, size_m: [" << number(o.footprint.width()) << ", " << number(o.footprint.depth()) << "]";
    out << ", height_m: " << number(o.height_m) << ", texture: " << o.texture;
    if (o.texture_variant > 0) out << ", texture_variant: " << o.texture_variant;
    out << "}\n";
  }
  const long theta_deg = std::lround(b.start_theta * 180.0 / std::numbers::pi);
  out << "\nrobot:\n  start: {x: " << number(b.start.x) << ", y: " << number(b.start.y) << ", theta_deg: " << theta_deg << "}\n";
  out << "\n# No route: the mission explores the floor with its coverage pattern, then visits every mote it found.\n";
  // No run.duration_s: the loader's default for a mission scales with the floor and the objects.
  out << "mission: {}\n\nrun: {seed: 1}\n";
  return out.str();
}

}  // namespace smartobj::sim::generator
