#include "sim/camera/scene_renderer.hpp"

#include <GL/osmesa.h>
#include <GL/gl.h>

#include <algorithm>
#include <cmath>
#include <map>
#include <numbers>
#include <stdexcept>
#include <string>
#include <utility>
#include <vector>

#include <opencv2/imgproc.hpp>

#include "sim/camera/gl_geometry.hpp"
#include "sim/textures/texture_catalog.hpp"

namespace smartobj::sim::camera {
namespace {

// Large user images are shrunk: beyond this the rasteriser only pays for texels it cannot show.
constexpr int kMaxTextureSide = 1024;

cv::Mat resolve_texture(const TextureSpec& t) {
  if (!t.image.empty()) {
    if (t.image.type() != CV_8UC3) throw std::invalid_argument("scene: texture image must be BGR CV_8UC3");
    return t.image;
  }
  if (!t.file.empty()) return textures::load_texture_image(t.file);
  if (!t.builtin.empty()) return textures::make_texture(t.builtin, t.seed);
  throw std::invalid_argument("scene: a texture has neither a built-in name, a file nor an image");
}

std::string texture_key(const TextureSpec& t) {
  if (!t.image.empty()) return "image:" + std::to_string(reinterpret_cast<std::uintptr_t>(t.image.data));
  if (!t.file.empty()) return "file:" + t.file;
  return "builtin:" + t.builtin + ":" + std::to_string(t.seed);
}

struct Drawable {
  GLuint list = 0;
  core::common::Pose2D pose;
  double base_z = 0.0;
};

}  // namespace

using core::common::Pose2D;

struct SceneRenderer::Impl {
  OSMesaContext ctx = nullptr;
  cv::Mat colour;  // BGRA, the context's colour buffer
  core::ports::CameraIntrinsics k;
  double near_m = 0.05, far_m = 50.0;
  Lighting lighting;
  cv::Scalar background;
  std::map<std::string, GLuint> textures;
  std::vector<Drawable> statics;  // floor, ceiling, walls, furniture
  std::vector<Drawable> objects;
  std::vector<Drawable> panes;  // glass, blended after everything opaque
  std::vector<std::pair<double, std::size_t>> pane_order;  // reused per frame: no allocation while rendering
  bool fast_sampling = false;
  double jitter_x = 0.0, jitter_y = 0.0;
  bool projection_set = false;

  void make_current() {
    if (OSMesaGetCurrentContext() == ctx) return;
    if (!OSMesaMakeCurrent(ctx, colour.data, GL_UNSIGNED_BYTE, colour.cols, colour.rows))
      throw std::runtime_error("OSMesaMakeCurrent failed");
    OSMesaPixelStore(OSMESA_Y_UP, 0);  // row 0 of the buffer is the top of the image
  }

  GLuint texture(const TextureSpec& spec) {
    const std::string key = texture_key(spec);
    if (auto it = textures.find(key); it != textures.end()) return it->second;
    cv::Mat img = resolve_texture(spec);
    const int side = std::max(img.cols, img.rows);
    if (side > kMaxTextureSide) {
      const double s = static_cast<double>(kMaxTextureSide) / side;
      cv::resize(img, img, {}, s, s, cv::INTER_AREA);
    }
    // Four bytes per texel: llvmpipe samples 8-bit RGBA/BGRA formats on its fast path, 3-byte RGB not.
    cv::Mat bgra;
    cv::cvtColor(img, bgra, cv::COLOR_BGR2BGRA);
    GLuint id = 0;
    glGenTextures(1, &id);
    glBindTexture(GL_TEXTURE_2D, id);
    glPixelStorei(GL_UNPACK_ALIGNMENT, 1);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_S, GL_REPEAT);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_T, GL_REPEAT);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_LINEAR);
    // Mipmaps keep distant, minified textures from aliasing into false features. Bilinear within the
    // nearest level: llvmpipe's trilinear path costs 3-4x more per frame (bench/camera/README.md).
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_LINEAR_MIPMAP_NEAREST);
    glTexParameteri(GL_TEXTURE_2D, GL_GENERATE_MIPMAP, GL_TRUE);
    glTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA8, bgra.cols, bgra.rows, 0, GL_BGRA, GL_UNSIGNED_BYTE, bgra.data);
    textures.emplace(key, id);
    return id;
  }

  template <typename Emit>
  GLuint compile(const TextureSpec& spec, Emit emit) {
    const GLuint tex = spec.flat ? 0 : texture(spec);
    const GLuint list = glGenLists(1);
    glNewList(list, GL_COMPILE);
    if (spec.flat) {
      const GLfloat c[4] = {static_cast<GLfloat>(spec.flat_bgr[2] / 255.0), static_cast<GLfloat>(spec.flat_bgr[1] / 255.0),
                            static_cast<GLfloat>(spec.flat_bgr[0] / 255.0), 1.0f};
      const GLfloat white[4] = {1, 1, 1, 1};
      glDisable(GL_TEXTURE_2D);
      glMaterialfv(GL_FRONT_AND_BACK, GL_AMBIENT_AND_DIFFUSE, c);
      emit();
      glMaterialfv(GL_FRONT_AND_BACK, GL_AMBIENT_AND_DIFFUSE, white);
      glEnable(GL_TEXTURE_2D);
    } else {
      glBindTexture(GL_TEXTURE_2D, tex);
      emit();
    }
    glEndList();
    return list;
  }

  // A glass wall: its frame (opaque, flat paint) joins the statics; the pane between the rails and posts
  // is a tinted box whose colour carries the pane's opacity as its alpha.
  void glass_wall(const Wall& w, const Pose2D& pose, double length) {
    const Glazing& g = w.glazing;
    const double fr = g.frame_m, h = w.height, t = w.thickness;
    if (fr > 0) {
      const auto piece = [](double x, double z, double sx, double sy, double sz) {
        glPushMatrix();
        glTranslated(x, 0.0, z);
        gl::emit_box(sx, sy, sz, 0.0);
        glPopMatrix();
      };
      const double post_x = 0.5 * (length - fr);
      statics.push_back({compile(TextureSpec::colour(g.frame_bgr), [&] {
                           piece(0.0, 0.0, length, t, fr);
                           piece(0.0, h - fr, length, t, fr);
                           piece(-post_x, fr, fr, t, h - 2 * fr);
                           piece(post_x, fr, fr, t, h - 2 * fr);
                         }), pose, 0.0});
    }
    const GLfloat c[4] = {static_cast<GLfloat>(g.tint_bgr[2] / 255.0), static_cast<GLfloat>(g.tint_bgr[1] / 255.0),
                          static_cast<GLfloat>(g.tint_bgr[0] / 255.0), static_cast<GLfloat>(g.opacity)};
    const GLfloat white[4] = {1, 1, 1, 1};
    const GLuint list = glGenLists(1);
    glNewList(list, GL_COMPILE);
    glDisable(GL_TEXTURE_2D);
    glMaterialfv(GL_FRONT_AND_BACK, GL_AMBIENT_AND_DIFFUSE, c);
    glPushMatrix();
    glTranslated(0.0, 0.0, fr);
    gl::emit_box(std::max(length - 2 * fr, 1e-3), t, h - 2 * fr, 0.0);
    glPopMatrix();
    glMaterialfv(GL_FRONT_AND_BACK, GL_AMBIENT_AND_DIFFUSE, white);
    glEnable(GL_TEXTURE_2D);
    glEndList();
    panes.push_back({list, pose, 0.0});
  }

  Drawable solid(const Solid& s) {
    const GLuint list = s.shape == Shape::kBox ? compile(s.texture, [&] { gl::emit_box(s.size_x, s.size_y, s.size_z, 0.0); })
                                               : compile(s.texture, [&] { gl::emit_cylinder(s.size_x, s.size_z); });
    return {list, s.pose, s.base_z};
  }

  // Frustum edges are the outer edges of the border pixels (pixel centres at integer coordinates); a
  // jitter of (dx, dy) pixels moves the image content by that much, for anti-aliasing sub-frames.
  void set_projection(double dx, double dy) {
    if (dx == jitter_x && dy == jitter_y && projection_set) return;
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    const double n = near_m, cx = k.cx + dx, cy = k.cy + dy;
    glFrustum(n * (-0.5 - cx) / k.fx, n * (k.width - 0.5 - cx) / k.fx, -n * (k.height - 0.5 - cy) / k.fy,
              n * (cy + 0.5) / k.fy, n, far_m);
    glMatrixMode(GL_MODELVIEW);
    jitter_x = dx;
    jitter_y = dy;
    projection_set = true;
  }

  void setup_state() {
    glViewport(0, 0, k.width, k.height);
    glEnable(GL_DEPTH_TEST);
    glEnable(GL_CULL_FACE);
    glCullFace(GL_BACK);
    glEnable(GL_TEXTURE_2D);
    glTexEnvi(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, GL_MODULATE);
    glShadeModel(GL_SMOOTH);
    glEnable(GL_LIGHTING);
    const GLfloat white[4] = {1, 1, 1, 1}, black[4] = {0, 0, 0, 1};
    glMaterialfv(GL_FRONT_AND_BACK, GL_AMBIENT, white);
    glMaterialfv(GL_FRONT_AND_BACK, GL_DIFFUSE, white);
    glMaterialfv(GL_FRONT_AND_BACK, GL_SPECULAR, black);
    const auto a = static_cast<GLfloat>(lighting.ambient);
    const GLfloat ambient[4] = {a, a, a, 1};
    glLightModelfv(GL_LIGHT_MODEL_AMBIENT, ambient);
    for (std::size_t i = 0; i < lighting.lights.size(); ++i) {
      const Light& l = lighting.lights[i];
      const GLenum id = GL_LIGHT0 + static_cast<GLenum>(i);
      const auto d = static_cast<GLfloat>(l.intensity);
      const GLfloat diffuse[4] = {d, d, d, 1};
      glEnable(id);
      glLightfv(id, GL_AMBIENT, black);
      glLightfv(id, GL_DIFFUSE, diffuse);
      glLightfv(id, GL_SPECULAR, black);
      glLightf(id, GL_CONSTANT_ATTENUATION, 1.0f);
      glLightf(id, GL_QUADRATIC_ATTENUATION,
               l.type == Light::Type::kPoint ? static_cast<GLfloat>(l.quadratic_attenuation) : 0.0f);
    }
    set_projection(0.0, 0.0);
    glMatrixMode(GL_MODELVIEW);
  }
};

SceneRenderer::SceneRenderer(const Scene& scene, const core::ports::CameraIntrinsics& k, double near_m, double far_m)
    : impl_(std::make_unique<Impl>()) {
  validate(scene);
  Impl& m = *impl_;
  m.k = k;
  m.near_m = near_m;
  m.far_m = far_m;
  m.lighting = scene.lighting;
  m.background = scene.background_bgr;
  m.colour.create(k.height, k.width, CV_8UC4);
  m.ctx = OSMesaCreateContextExt(OSMESA_BGRA, 24, 0, 0, nullptr);
  if (m.ctx == nullptr) throw std::runtime_error("OSMesa: could not create an off-screen GL context");
  m.make_current();
  m.setup_state();
  if (scene.has_floor) {
    const Floor& f = scene.floor;
    m.statics.push_back({m.compile(f.texture, [&] { gl::emit_plane(f.min_x, f.min_y, f.max_x, f.max_y, 0.0, true, f.tile_m); }), {}, 0.0});
    if (scene.ceiling.enabled) {
      m.statics.push_back({m.compile(scene.ceiling.texture, [&] {
                             gl::emit_plane(f.min_x, f.min_y, f.max_x, f.max_y, scene.ceiling.height, false, f.tile_m);
                           }), {}, 0.0});
    }
  }
  for (const Wall& w : scene.walls) {
    const double dx = w.b.x - w.a.x, dy = w.b.y - w.a.y;
    const double len = std::hypot(dx, dy);
    // A wall is a box along its segment, extended by half its thickness so corners close.
    const core::common::Pose2D pose{0.5 * (w.a.x + w.b.x), 0.5 * (w.a.y + w.b.y), std::atan2(dy, dx)};
    if (w.glass) {
      m.glass_wall(w, pose, len + w.thickness);
      continue;
    }
    m.statics.push_back({m.compile(w.texture, [&] { gl::emit_box(len + w.thickness, w.thickness, w.height, w.tile_m); }),
                         pose, 0.0});
  }
  for (const Solid& s : scene.furniture) m.statics.push_back(m.solid(s));
  for (const Solid& s : scene.objects) m.objects.push_back(m.solid(s));
  glFinish();
}

SceneRenderer::~SceneRenderer() {
  if (impl_ && impl_->ctx) {
    if (OSMesaGetCurrentContext() == impl_->ctx) OSMesaMakeCurrent(nullptr, nullptr, 0, 0, 0);
    OSMesaDestroyContext(impl_->ctx);
  }
}

const cv::Mat& SceneRenderer::render(const CameraPose3D& p, double jitter_x_px, double jitter_y_px) {
  Impl& m = *impl_;
  m.make_current();
  m.set_projection(jitter_x_px, jitter_y_px);
  glClearColor(static_cast<GLfloat>(m.background[2] / 255.0), static_cast<GLfloat>(m.background[1] / 255.0),
               static_cast<GLfloat>(m.background[0] / 255.0), 1.0f);
  glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
  // View matrix: rows are the camera's right, up and backward axes in world coordinates.
  const double cy = std::cos(p.yaw), sy = std::sin(p.yaw), cp = std::cos(p.pitch), sp = std::sin(p.pitch);
  const double f[3] = {cy * cp, sy * cp, sp};
  const double r[3] = {sy, -cy, 0.0};
  const double u[3] = {r[1] * f[2] - r[2] * f[1], r[2] * f[0] - r[0] * f[2], r[0] * f[1] - r[1] * f[0]};
  const double e[3] = {p.x, p.y, p.z};
  auto dot = [](const double* a, const double* b) { return a[0] * b[0] + a[1] * b[1] + a[2] * b[2]; };
  const GLdouble view[16] = {r[0], u[0], -f[0], 0, r[1], u[1], -f[1], 0, r[2], u[2], -f[2], 0,
                             -dot(r, e), -dot(u, e), dot(f, e), 1};
  glLoadMatrixd(view);
  for (std::size_t i = 0; i < m.lighting.lights.size(); ++i) {
    const Light& l = m.lighting.lights[i];
    const GLfloat pos[4] = {static_cast<GLfloat>(l.x), static_cast<GLfloat>(l.y), static_cast<GLfloat>(l.z),
                            l.type == Light::Type::kPoint ? 1.0f : 0.0f};
    glLightfv(GL_LIGHT0 + static_cast<GLenum>(i), GL_POSITION, pos);
  }
  auto draw = [](const Drawable& d) {
    glPushMatrix();
    glTranslated(d.pose.x, d.pose.y, d.base_z);
    glRotated(d.pose.theta * 180.0 / std::numbers::pi, 0, 0, 1);
    glCallList(d.list);
    glPopMatrix();
  };
  // Objects and furniture first: the early depth test then skips the wall and floor fragments they hide.
  for (const Drawable& d : m.objects) draw(d);
  for (auto it = m.statics.rbegin(); it != m.statics.rend(); ++it) draw(*it);
  if (!m.panes.empty()) {
    // Glass last, farthest first so a near pane is blended over a far one; it writes no depth, so what is
    // behind it stays visible and nothing drawn later could be hidden by it.
    auto& order = m.pane_order;
    order.clear();
    for (std::size_t i = 0; i < m.panes.size(); ++i)
      order.emplace_back(-std::hypot(m.panes[i].pose.x - p.x, m.panes[i].pose.y - p.y), i);
    std::sort(order.begin(), order.end());
    glEnable(GL_BLEND);
    glBlendFunc(GL_SRC_ALPHA, GL_ONE_MINUS_SRC_ALPHA);
    glDepthMask(GL_FALSE);
    for (const auto& [key, i] : order) draw(m.panes[i]);
    glDepthMask(GL_TRUE);
    glDisable(GL_BLEND);
  }
  glFinish();
  return m.colour;
}

void SceneRenderer::set_fast_sampling(bool on) {
  Impl& m = *impl_;
  if (on == m.fast_sampling) return;
  m.make_current();
  for (const auto& [key, id] : m.textures) {
    glBindTexture(GL_TEXTURE_2D, id);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, on ? GL_NEAREST_MIPMAP_NEAREST : GL_LINEAR_MIPMAP_NEAREST);
  }
  m.fast_sampling = on;
}

void SceneRenderer::set_intrinsics(const core::ports::CameraIntrinsics& k) {
  Impl& m = *impl_;
  if (k.width != m.k.width || k.height != m.k.height) throw std::invalid_argument("SceneRenderer: intrinsics of another resolution");
  m.k = k;
  m.projection_set = false;  // the next render loads the new frustum
}

void SceneRenderer::set_object_pose(std::size_t index, const core::common::Pose2D& pose) {
  impl_->objects.at(index).pose = pose;
}
std::size_t SceneRenderer::object_count() const { return impl_->objects.size(); }
double SceneRenderer::brightness() const { return impl_->lighting.brightness; }

std::string SceneRenderer::gl_renderer_name() const {
  impl_->make_current();
  const auto* s = reinterpret_cast<const char*>(glGetString(GL_RENDERER));
  return s ? s : "unknown";
}

}  // namespace smartobj::sim::camera
