#pragma once
// Drawing primitives for the procedural textures. Every random choice comes from the Rng passed in and
// every primitive is an integer OpenCV drawing call, so a texture's bytes are a pure function of its seed.
#include <opencv2/core.hpp>

#include "core/common/rng.hpp"

namespace smartobj::sim::textures {

using core::common::Rng;

// A small set of colours a texture family shares (a smart object and its look-alike use the same one).
struct Palette {
  cv::Scalar base;
  cv::Scalar primary;
  cv::Scalar secondary;
  cv::Scalar accent;
  cv::Scalar ink;
};

// A colour given as people write it (red, green, blue) in OpenCV's BGR order.
inline cv::Scalar bgr(int r, int g, int b) { return cv::Scalar(b, g, r); }

cv::Scalar jitter(const cv::Scalar& c, Rng& rng, double amount);
cv::Scalar pick(const Palette& p, Rng& rng);  // one of primary/secondary/accent/ink

// Lines of random "words" made of random letters and digits: text-like glyphs, rich in corners.
void draw_text_block(cv::Mat& img, Rng& rng, const cv::Rect& area, const cv::Scalar& colour, double scale,
                     int thickness = 1);
// A single large word (a brand name) centred in `area`.
void draw_title(cv::Mat& img, Rng& rng, const cv::Rect& area, const cv::Scalar& colour, int letters);
// A logo: nested rings, a star polygon and a few spokes, all seeded.
void draw_logo(cv::Mat& img, Rng& rng, cv::Point centre, int radius, const Palette& p);
void draw_stripes(cv::Mat& img, const cv::Rect& area, int period, int width, const cv::Scalar& colour,
                  bool vertical);
void draw_checker(cv::Mat& img, const cv::Rect& area, int cell, const cv::Scalar& a, const cv::Scalar& b);
// Filled ellipses at random places and sizes ("blobs"), clipped to `area`.
void draw_blobs(cv::Mat& img, Rng& rng, const cv::Rect& area, int count, int min_r, int max_r,
                const Palette& p);
// Random thin line segments (scribbles, grain), clipped to `area`.
void draw_scribbles(cv::Mat& img, Rng& rng, const cv::Rect& area, int count, int max_len,
                    const cv::Scalar& colour, int thickness = 1);
// A barcode strip: bars of random width.
void draw_barcode(cv::Mat& img, Rng& rng, const cv::Rect& area);
// Per-pixel brightness grain of +-amount (deterministic), to give plain materials some texture.
void add_grain(cv::Mat& img, Rng& rng, double amount);
// Smooth low-frequency brightness variation (blurred random field), amplitude in [0, 1].
void add_mottle(cv::Mat& img, Rng& rng, int cells, double amplitude);

}  // namespace smartobj::sim::textures
