#include "sim/camera/gl_geometry.hpp"

#include <GL/gl.h>

#include <algorithm>
#include <cmath>
#include <numbers>

namespace smartobj::sim::camera::gl {
namespace {

// Fixed-function lighting is evaluated per vertex, so large faces are cut into cells this big for the
// falloff of point lights to show.
constexpr double kCellM = 0.5;

struct V3 {
  double x, y, z;
};
V3 operator+(V3 a, V3 b) { return {a.x + b.x, a.y + b.y, a.z + b.z}; }
V3 operator*(V3 a, double k) { return {a.x * k, a.y * k, a.z * k}; }

// A face seen from outside: origin at its bottom-left, `right` and `up` spanning it, normal out.
// Texture t = 0 is the image's top row; (s0..s1, t0..t1) is the face's texture window.
void emit_face(V3 origin, V3 right, V3 up, V3 normal, double w, double h, double s1, double t1) {
  const int nu = std::max(1, static_cast<int>(std::ceil(w / kCellM)));
  const int nv = std::max(1, static_cast<int>(std::ceil(h / kCellM)));
  glNormal3d(normal.x, normal.y, normal.z);
  glBegin(GL_QUADS);
  for (int j = 0; j < nv; ++j)
    for (int i = 0; i < nu; ++i) {
      const double u0 = static_cast<double>(i) / nu, u1 = static_cast<double>(i + 1) / nu;
      const double v0 = static_cast<double>(j) / nv, v1 = static_cast<double>(j + 1) / nv;
      const double us[4] = {u0, u1, u1, u0}, vs[4] = {v0, v0, v1, v1};  // CCW from outside
      for (int k = 0; k < 4; ++k) {
        const V3 p = origin + right * (us[k] * w) + up * (vs[k] * h);
        glTexCoord2d(us[k] * s1, (1.0 - vs[k]) * t1);
        glVertex3d(p.x, p.y, p.z);
      }
    }
  glEnd();
}

}  // namespace

void emit_box(double sx, double sy, double sz, double tile_m) {
  const double hx = 0.5 * sx, hy = 0.5 * sy;
  auto reps = [&](double len) { return tile_m > 0 ? len / tile_m : 1.0; };
  // +x, -x, +y, -y sides; right = z x normal.
  emit_face({hx, -hy, 0}, {0, 1, 0}, {0, 0, 1}, {1, 0, 0}, sy, sz, reps(sy), reps(sz));
  emit_face({-hx, hy, 0}, {0, -1, 0}, {0, 0, 1}, {-1, 0, 0}, sy, sz, reps(sy), reps(sz));
  emit_face({hx, hy, 0}, {-1, 0, 0}, {0, 0, 1}, {0, 1, 0}, sx, sz, reps(sx), reps(sz));
  emit_face({-hx, -hy, 0}, {1, 0, 0}, {0, 0, 1}, {0, -1, 0}, sx, sz, reps(sx), reps(sz));
  // Top, seen from above with the image's up along +x.
  emit_face({-hx, hy, sz}, {0, -1, 0}, {1, 0, 0}, {0, 0, 1}, sy, sx, reps(sy), reps(sx));
}

void emit_cylinder(double diameter, double height, int segments) {
  const double r = 0.5 * diameter;
  const int nv = std::max(1, static_cast<int>(std::ceil(height / kCellM)));
  glBegin(GL_QUADS);
  for (int i = 0; i < segments; ++i) {
    const double a0 = 2.0 * std::numbers::pi * i / segments, a1 = 2.0 * std::numbers::pi * (i + 1) / segments;
    for (int j = 0; j < nv; ++j) {
      const double z0 = height * j / nv, z1 = height * (j + 1) / nv;
      const double as[4] = {a0, a1, a1, a0}, zs[4] = {z0, z0, z1, z1};
      for (int k = 0; k < 4; ++k) {
        const double c = std::cos(as[k]), s = std::sin(as[k]);
        glNormal3d(c, s, 0.0);
        // Increasing angle runs to the viewer's right, so the texture is not mirrored.
        glTexCoord2d(as[k] / (2.0 * std::numbers::pi), 1.0 - zs[k] / height);
        glVertex3d(r * c, r * s, zs[k]);
      }
    }
  }
  glEnd();
  glNormal3d(0, 0, 1);
  glBegin(GL_TRIANGLES);
  for (int i = 0; i < segments; ++i) {
    const double a0 = 2.0 * std::numbers::pi * i / segments, a1 = 2.0 * std::numbers::pi * (i + 1) / segments;
    const double xs[3] = {0.0, r * std::cos(a0), r * std::cos(a1)}, ys[3] = {0.0, r * std::sin(a0), r * std::sin(a1)};
    for (int k = 0; k < 3; ++k) {
      glTexCoord2d(0.5 - 0.5 * ys[k] / r, 0.5 - 0.5 * xs[k] / r);
      glVertex3d(xs[k], ys[k], height);
    }
  }
  glEnd();
}

void emit_plane(double min_x, double min_y, double max_x, double max_y, double z, bool facing_up, double tile_m) {
  const double w = max_x - min_x, h = max_y - min_y;
  const double reps_x = w / tile_m, reps_y = h / tile_m;
  if (facing_up)
    emit_face({min_x, min_y, z}, {1, 0, 0}, {0, 1, 0}, {0, 0, 1}, w, h, reps_x, reps_y);
  else
    emit_face({max_x, min_y, z}, {-1, 0, 0}, {0, 1, 0}, {0, 0, -1}, w, h, reps_x, reps_y);
}

}  // namespace smartobj::sim::camera::gl
