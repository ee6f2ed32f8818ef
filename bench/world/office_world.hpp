#pragma once
// A 10 m x 8 m office built in code for the physics benchmark: three rooms joined by three doors,
// eleven pieces of furniture, twenty objects (half on desks), and a waypoint loop through every room.
#include <string>

#include "sim/scenario/scenario.hpp"

namespace smartobj::bench::world {

namespace sc = sim::scenario;

inline sc::Wall wall(std::initializer_list<sc::Point2D> points) {
  sc::Wall w;
  w.points = points;
  return w;
}

inline sc::Furniture furniture(const std::string& name, double x, double y, double sx, double sy, double theta = 0.0) {
  sc::Furniture f;
  f.name = name;
  f.pose = {x, y, theta};
  f.size_x_m = sx;
  f.size_y_m = sy;
  return f;
}

inline sc::SceneObject object(const std::string& name, double x, double y, double base_z, bool cylinder) {
  sc::SceneObject o;
  o.name = name;
  o.pose = {x, y, 0.0};
  o.base_z_m = base_z;
  o.shape = cylinder ? sc::Shape::kCylinder : sc::Shape::kBox;
  o.size_x_m = cylinder ? 0.3 : 0.25;
  o.size_y_m = 0.25;
  return o;
}

inline sc::Scenario office_scenario() {
  sc::Scenario s;
  s.name = "bench office";
  s.bounds = {{0.0, 0.0}, {10.0, 8.0}};
  // Left room | right rooms at x = 4 (doors at y 1.5-2.5 and 5.5-6.5); right rooms split at y = 4
  // (door at x 6.5-7.5).
  s.walls = {wall({{4.0, 0.0}, {4.0, 1.5}}), wall({{4.0, 2.5}, {4.0, 5.5}}), wall({{4.0, 6.5}, {4.0, 8.0}}),
             wall({{4.0, 4.0}, {6.5, 4.0}}), wall({{7.5, 4.0}, {10.0, 4.0}})};
  s.furniture = {furniture("desk L1", 1.0, 7.3, 1.2, 0.6),  furniture("desk L2", 2.8, 7.3, 1.2, 0.6),
                 furniture("table L", 0.6, 4.0, 0.8, 0.8),  furniture("shelf L", 3.7, 0.6, 0.4, 1.0),
                 furniture("desk B1", 5.5, 0.4, 1.2, 0.6),  furniture("desk B2", 8.5, 0.4, 1.2, 0.6),
                 furniture("table B", 8.8, 2.8, 0.8, 0.8),  furniture("desk T1", 9.6, 6.0, 0.6, 1.2),
                 furniture("desk T2", 5.2, 7.6, 1.2, 0.6),  furniture("desk T3", 7.6, 7.6, 1.2, 0.6),
                 furniture("shelf T", 4.4, 4.9, 0.4, 1.0)};
  s.objects = {
      // On desks and tables: above the robot, not obstacles.
      object("mug", 0.8, 7.3, 0.75, true), object("book", 1.3, 7.3, 0.75, false),
      object("phone", 2.6, 7.3, 0.75, false), object("lamp", 3.1, 7.3, 0.75, true),
      object("box", 0.6, 4.0, 0.75, false), object("cup", 5.3, 0.4, 0.75, true),
      object("stapler", 8.3, 0.4, 0.75, false), object("vase", 8.8, 2.8, 0.75, true),
      object("radio", 9.6, 6.2, 0.75, false), object("kettle", 7.6, 7.6, 0.75, true),
      // On the floor: obstacles.
      object("bin L", 0.3, 0.3, 0.0, true), object("crate L", 3.6, 3.0, 0.0, false),
      object("plant L", 0.3, 6.0, 0.0, true), object("bin B", 4.3, 0.3, 0.0, true),
      object("crate B", 9.6, 1.5, 0.0, false), object("plant B", 6.0, 3.6, 0.0, true),
      object("bin T", 9.7, 7.7, 0.0, true), object("crate T", 6.2, 4.5, 0.0, false),
      object("plant T", 8.6, 4.4, 0.0, true), object("printer", 2.0, 0.3, 0.0, false)};
  s.robot.start = {1.0, 2.0, 0.0};
  s.robot.odometry_error = {1.002, 0.998, 1.01, 0.005};
  s.route.waypoints = {{3.3, 2.0}, {4.7, 2.0}, {7.0, 2.0}, {7.0, 3.3}, {7.0, 4.7}, {7.5, 6.0}, {6.0, 6.0},
                       {4.7, 6.0}, {3.3, 6.0}, {2.0, 6.0}, {2.3, 4.0}, {2.0, 2.5}, {1.0, 2.0}};
  s.route.loop = true;
  s.run.duration_s = 600.0;
  s.run.physics_step_s = 0.01;
  return s;
}

}  // namespace smartobj::bench::world
