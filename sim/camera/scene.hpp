#pragma once
// What the camera can see: a plain description the host builds from its scenario. World frame: x, y on
// the floor, z up, metres; yaw in radians about z. The renderer copies what it needs at construction.
#include <cstdint>
#include <string>
#include <vector>

#include <opencv2/core/mat.hpp>

#include "core/common/pose2d.hpp"

namespace smartobj::sim::camera {

// A texture is a built-in name (sim/textures), a user image file, an image given directly, or a flat
// colour; the first of flat, image, file, builtin that is set wins.
struct TextureSpec {
  std::string builtin;     // e.g. "mug", "cardboard", "floor_tiles"
  std::uint64_t seed = 0;  // variant of a built-in texture
  std::string file;        // path to a PNG/JPEG
  cv::Mat image;           // BGR CV_8UC3
  // Untextured, lit surface of one colour (plain paint): no texture sampling, the cheapest to render.
  bool flat = false;
  cv::Scalar flat_bgr{200, 200, 200};

  static TextureSpec named(std::string name, std::uint64_t seed = 0) { return {std::move(name), seed, {}, {}}; }
  static TextureSpec from_file(std::string path) { return {{}, 0, std::move(path), {}}; }
  static TextureSpec from_image(cv::Mat img) { return {{}, 0, {}, std::move(img)}; }
  static TextureSpec colour(cv::Scalar bgr) { return {{}, 0, {}, {}, true, bgr}; }
};

struct Floor {
  double min_x = -10, min_y = -10, max_x = 10, max_y = 10;
  double tile_m = 1.0;  // the texture repeats every tile_m metres
  TextureSpec texture = TextureSpec::named("floor_tiles");
};

struct Ceiling {
  bool enabled = false;
  double height = 2.6;
  TextureSpec texture = TextureSpec::named("wall_paint");
};

// How a glass wall looks: a tinted pane the camera sees through, in an opaque frame. The pane is blended
// over what is behind it and leaves the depth buffer alone, so nothing behind it is hidden.
struct Glazing {
  cv::Scalar tint_bgr{205, 215, 195};  // the pane's own colour (lit like any surface)
  double opacity = 0.12;               // share of that colour in a pixel seen through the pane, 0..1
  double frame_m = 0.04;               // width of the frame's rails and posts (0: a bare pane)
  cv::Scalar frame_bgr{95, 95, 100};
};

// A wall is a segment with a thickness and a height, standing on the floor.
struct Wall {
  core::common::Point2D a, b;
  double height = 2.5, thickness = 0.10;
  double tile_m = 1.0;
  TextureSpec texture = TextureSpec::named("wall_paint");  // unused for glass
  bool glass = false;  // see-through: drawn as `glazing` after every opaque surface
  Glazing glazing;
};

enum class Shape { kBox, kCylinder };

// Furniture and objects alike: a textured box or cylinder standing at (pose.x, pose.y) with its base at
// `base_z` (e.g. on a table top). Box: size_x along its yaw, size_y across, size_z up. Cylinder: size_x
// is the diameter. A box shows its texture whole on each side and on top; a cylinder wraps it around.
struct Solid {
  std::string name;  // for the host's bookkeeping; not rendered
  Shape shape = Shape::kBox;
  core::common::Pose2D pose;
  double base_z = 0.0;
  double size_x = 0.2, size_y = 0.2, size_z = 0.2;
  TextureSpec texture = TextureSpec::named("cardboard");
};

struct Light {
  enum class Type { kPoint, kDirectional };
  Type type = Type::kPoint;
  double x = 0, y = 0, z = 2.5;  // position (point) or direction *towards* the light (directional)
  double intensity = 0.6;        // relative diffuse contribution, 0..1
  double quadratic_attenuation = 0.02;  // point lights: 1 / (1 + q d^2)
};

struct Lighting {
  double ambient = 0.45;         // relative, 0..1
  std::vector<Light> lights;     // at most 8 (the fixed-function pipeline's limit)
  // Photometric scale of the whole scene: 1 = normally lit office, 0.1 = dim. It sets how much light
  // reaches the sensor (hence exposure, gain and noise), not the rendered shading.
  double brightness = 1.0;
};

struct Scene {
  bool has_floor = true;
  Floor floor;
  Ceiling ceiling;
  std::vector<Wall> walls;
  std::vector<Solid> furniture;
  std::vector<Solid> objects;
  Lighting lighting;
  cv::Scalar background_bgr{40, 40, 40};  // what is seen where nothing is
};

// Throws std::invalid_argument naming the offending element if the scene is malformed.
void validate(const Scene& scene);

}  // namespace smartobj::sim::camera
