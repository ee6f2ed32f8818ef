#include "sim/world/static_geometry.hpp"

#include <cmath>
#include <stdexcept>

namespace smartobj::sim::world {
namespace {

std::string where_text(const scenario::SourceLocation& where) {
  return where.file.empty() ? std::string("(built in code)") : where.to_string();
}

bool finite(const Pose2D& p) { return std::isfinite(p.x) && std::isfinite(p.y) && std::isfinite(p.theta); }

void add_wall_segment(std::vector<Obstacle>& out, const Point2D& a, const Point2D& b, const scenario::Wall& wall,
                      std::size_t wall_index, std::size_t segment) {
  const double length = core::common::distance(a, b);
  if (!(length > 1e-9)) {
    throw std::invalid_argument(where_text(wall.where) + ": wall " + std::to_string(wall_index) + " segment " +
                                std::to_string(segment) + " has zero length (repeated point)");
  }
  Obstacle o;
  o.kind = ObstacleKind::kWall;
  o.shape = ObstacleShape::kBox;
  o.pose = {(a.x + b.x) / 2.0, (a.y + b.y) / 2.0, std::atan2(b.y - a.y, b.x - a.x)};
  // Half a thickness beyond each end closes the corner with the next segment.
  o.half_x_m = length / 2.0 + wall.thickness_m / 2.0;
  o.half_y_m = wall.thickness_m / 2.0;
  o.height_m = wall.height_m;
  o.source_index = wall_index;
  o.material = wall.material;
  o.name = "wall " + std::to_string(wall_index);
  out.push_back(o);
}

void add_walls(std::vector<Obstacle>& out, const scenario::Scenario& s) {
  for (std::size_t i = 0; i < s.walls.size(); ++i) {
    const scenario::Wall& w = s.walls[i];
    const std::string id = where_text(w.where) + ": wall " + std::to_string(i);
    if (w.points.size() < 2) throw std::invalid_argument(id + " needs at least two points");
    if (!(w.thickness_m > 0.0) || !std::isfinite(w.thickness_m)) {
      throw std::invalid_argument(id + " has thickness_m " + std::to_string(w.thickness_m) + ", expected > 0");
    }
    for (const Point2D& p : w.points) {
      if (!std::isfinite(p.x) || !std::isfinite(p.y)) throw std::invalid_argument(id + " has a non-finite point");
    }
    for (std::size_t k = 0; k + 1 < w.points.size(); ++k) add_wall_segment(out, w.points[k], w.points[k + 1], w, i, k);
    if (w.closed && w.points.size() > 2) {
      add_wall_segment(out, w.points.back(), w.points.front(), w, i, w.points.size() - 1);
    }
  }
}

void add_boundaries(std::vector<Obstacle>& out, const scenario::Scenario& s, const StaticGeometryConfig& opt) {
  const Point2D lo = s.bounds.min, hi = s.bounds.max;
  if (!(hi.x > lo.x) || !(hi.y > lo.y)) throw std::invalid_argument("bounds: max must exceed min on both axes");
  const double t = opt.boundary_thickness_m;
  const double cx = (lo.x + hi.x) / 2.0, cy = (lo.y + hi.y) / 2.0;
  const double hx = (hi.x - lo.x) / 2.0 + t, hy = (hi.y - lo.y) / 2.0 + t;  // overlap at the corners
  const Obstacle sides[4] = {
      {ObstacleKind::kBoundary, ObstacleShape::kBox, {cx, lo.y - t / 2.0, 0.0}, hx, t / 2.0, 0.0, 0.0, 0, {}, {}},
      {ObstacleKind::kBoundary, ObstacleShape::kBox, {hi.x + t / 2.0, cy, 0.0}, t / 2.0, hy, 0.0, 0.0, 1, {}, {}},
      {ObstacleKind::kBoundary, ObstacleShape::kBox, {cx, hi.y + t / 2.0, 0.0}, hx, t / 2.0, 0.0, 0.0, 2, {}, {}},
      {ObstacleKind::kBoundary, ObstacleShape::kBox, {lo.x - t / 2.0, cy, 0.0}, t / 2.0, hy, 0.0, 0.0, 3, {}, {}},
  };
  const char* side_names[4] = {"bounds (bottom)", "bounds (right)", "bounds (top)", "bounds (left)"};
  for (Obstacle o : sides) {
    o.name = side_names[o.source_index];
    o.height_m = 2.5;
    o.material = opt.boundary_material;
    out.push_back(o);
  }
}

void add_furniture(std::vector<Obstacle>& out, const scenario::Scenario& s) {
  for (std::size_t i = 0; i < s.furniture.size(); ++i) {
    const scenario::Furniture& f = s.furniture[i];
    if (!(f.size_x_m > 0.0) || !(f.size_y_m > 0.0) || !finite(f.pose)) {
      throw std::invalid_argument(where_text(f.where) + ": furniture '" + f.name +
                                  "' needs a finite pose and size_x_m, size_y_m > 0");
    }
    Obstacle o;
    o.kind = ObstacleKind::kFurniture;
    o.pose = f.pose;
    o.half_x_m = f.size_x_m / 2.0;
    o.half_y_m = f.size_y_m / 2.0;
    o.height_m = f.height_m;
    o.source_index = i;
    o.name = "furniture '" + f.name + "'";
    out.push_back(o);
  }
}

void add_objects(std::vector<Obstacle>& out, const scenario::Scenario& s, const StaticGeometryConfig& opt) {
  for (std::size_t i = 0; i < s.objects.size(); ++i) {
    const scenario::SceneObject& obj = s.objects[i];
    if (obj.base_z_m >= opt.obstacle_max_base_z_m) continue;  // on a desk: above the robot's body
    const bool cylinder = obj.shape == scenario::Shape::kCylinder;
    if (!(obj.size_x_m > 0.0) || (!cylinder && !(obj.size_y_m > 0.0)) || !finite(obj.pose)) {
      throw std::invalid_argument(where_text(obj.where) + ": object '" + obj.name +
                                  "' needs a finite pose and positive sizes");
    }
    Obstacle o;
    o.kind = ObstacleKind::kObject;
    o.shape = cylinder ? ObstacleShape::kCircle : ObstacleShape::kBox;
    o.pose = obj.pose;
    o.half_x_m = obj.size_x_m / 2.0;
    o.half_y_m = (cylinder ? obj.size_x_m : obj.size_y_m) / 2.0;
    o.radius_m = cylinder ? obj.size_x_m / 2.0 : 0.0;
    o.height_m = obj.base_z_m + obj.height_m;
    o.source_index = i;
    o.name = "object '" + obj.name + "'";
    out.push_back(o);
  }
}

}  // namespace

std::vector<Obstacle> build_static_geometry(const scenario::Scenario& scenario, const StaticGeometryConfig& options) {
  std::vector<Obstacle> out;
  add_boundaries(out, scenario, options);
  add_walls(out, scenario);
  add_furniture(out, scenario);
  add_objects(out, scenario, options);
  return out;
}

}  // namespace smartobj::sim::world
