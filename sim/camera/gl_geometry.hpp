#pragma once
// Immediate-mode emitters for the solids, called while compiling display lists (GL context current).
#include "sim/camera/scene.hpp"

namespace smartobj::sim::camera::gl {

// Box centred on the origin in x and y, from z = 0 to size_z, sides and top (the bottom is never seen).
// tile_m > 0: texture repeats every tile_m metres (walls); 0: the whole texture on each face (objects).
void emit_box(double size_x, double size_y, double size_z, double tile_m);
// Cylinder of the given diameter and height; texture wrapped once around the side, disc-mapped on top.
void emit_cylinder(double diameter, double height, int segments = 32);
// Horizontal rectangle at height z facing up (floor) or down (ceiling), tessellated for per-vertex lighting.
void emit_plane(double min_x, double min_y, double max_x, double max_y, double z, bool facing_up, double tile_m);

}  // namespace smartobj::sim::camera::gl
