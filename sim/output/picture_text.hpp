#pragma once
// Text that fits its picture: a label kept inside an area however close to the edge its anchor is, and a
// caption wrapped (or, for a word wider than the picture, shrunk) to the picture's width.
#include <string>
#include <vector>

#include <opencv2/core.hpp>

namespace smartobj::sim::output {

// How wide `text` is at `scale`, in the font of every picture's text, in pixels.
int text_width(const std::string& text, double scale);

// The box `text` covers when drawn with its baseline's left end at `origin` (descenders included).
cv::Rect text_box(const std::string& text, cv::Point origin, double scale);

// Draws `text` at `origin`, moved the least needed to lie wholly inside `area`; returns the box it covers.
cv::Rect draw_text_inside(cv::Mat& img, const std::string& text, cv::Point origin, double scale,
                          const cv::Scalar& colour, const cv::Rect& area);

// `text` broken at spaces into lines at most `width_px` wide at `scale`; a single word wider than that is
// a line of its own (the caller shrinks the scale for it).
std::vector<std::string> wrap_text(const std::string& text, int width_px, double scale);

// A white-on-black caption band across the top of `img`, as many lines high as the caption needs to fit
// the width; returns the band's height.
int draw_caption_band(cv::Mat& img, const std::string& caption);

}  // namespace smartobj::sim::output
