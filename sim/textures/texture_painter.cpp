#include "sim/textures/texture_painter.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <string>
#include <vector>

#include <opencv2/imgproc.hpp>

namespace smartobj::sim::textures {
namespace {

int rand_int(Rng& rng, int lo, int hi) {  // [lo, hi]
  return lo + static_cast<int>(rng.uniform_int(static_cast<std::uint64_t>(hi - lo + 1)));
}

std::string random_word(Rng& rng, int letters) {
  static constexpr char kChars[] = "ABCDEFGHJKLMNPQRSTUVWXYZ0123456789abdefghkmnqrt#&%";
  std::string w;
  for (int i = 0; i < letters; ++i) w += kChars[rng.uniform_int(sizeof(kChars) - 1)];
  return w;
}

constexpr int kFonts[] = {cv::FONT_HERSHEY_SIMPLEX, cv::FONT_HERSHEY_DUPLEX, cv::FONT_HERSHEY_COMPLEX,
                          cv::FONT_HERSHEY_TRIPLEX, cv::FONT_HERSHEY_PLAIN};

}  // namespace

cv::Scalar jitter(const cv::Scalar& c, Rng& rng, double amount) {
  cv::Scalar out;
  for (int i = 0; i < 3; ++i) out[i] = std::clamp(c[i] + rng.uniform(-amount, amount), 0.0, 255.0);
  return out;
}

cv::Scalar pick(const Palette& p, Rng& rng) {
  switch (rng.uniform_int(4)) {
    case 0: return p.primary;
    case 1: return p.secondary;
    case 2: return p.accent;
    default: return p.ink;
  }
}

void draw_text_block(cv::Mat& img, Rng& rng, const cv::Rect& area, const cv::Scalar& colour, double scale,
                     int thickness) {
  cv::Mat roi = img(area & cv::Rect(0, 0, img.cols, img.rows));
  const int font = kFonts[rng.uniform_int(std::size(kFonts))];
  int baseline = 0;
  const int line_h = cv::getTextSize("Ag", font, scale, thickness, &baseline).height + baseline + 2;
  for (int y = line_h; y < roi.rows; y += line_h) {
    int x = rand_int(rng, 0, 6);
    while (x < roi.cols) {
      const std::string w = random_word(rng, rand_int(rng, 2, 7));
      cv::putText(roi, w, {x, y - baseline}, font, scale, colour, thickness, cv::LINE_AA);
      x += cv::getTextSize(w + " ", font, scale, thickness, &baseline).width;
    }
  }
}

void draw_title(cv::Mat& img, Rng& rng, const cv::Rect& area, const cv::Scalar& colour, int letters) {
  const int font = kFonts[rng.uniform_int(4)];  // not PLAIN: titles are bold
  const std::string w = random_word(rng, letters);
  const int thickness = std::max(2, area.height / 14);
  int baseline = 0;
  const cv::Size unit = cv::getTextSize(w, font, 1.0, thickness, &baseline);
  const double scale = std::min(area.width * 0.92 / unit.width, area.height * 0.8 / (unit.height + baseline));
  const cv::Size sz = cv::getTextSize(w, font, scale, thickness, &baseline);
  const cv::Point org(area.x + (area.width - sz.width) / 2, area.y + (area.height + sz.height) / 2);
  cv::putText(img, w, org, font, scale, colour, thickness, cv::LINE_AA);
}

void draw_logo(cv::Mat& img, Rng& rng, cv::Point centre, int radius, const Palette& p) {
  cv::circle(img, centre, radius, p.primary, cv::FILLED, cv::LINE_AA);
  cv::circle(img, centre, radius * 4 / 5, p.base, cv::FILLED, cv::LINE_AA);
  // A star with a seeded number of points and inner radius: each logo's corner layout differs.
  const int points = rand_int(rng, 5, 9);
  const double inner = rng.uniform(0.3, 0.55);
  const double phase = rng.uniform(0.0, 2.0 * std::numbers::pi);
  std::vector<cv::Point> star;
  for (int i = 0; i < 2 * points; ++i) {
    const double r = (i % 2 == 0 ? 0.75 : 0.75 * inner) * radius;
    const double a = phase + i * std::numbers::pi / points;
    star.emplace_back(centre.x + static_cast<int>(std::lround(r * std::cos(a))),
                      centre.y + static_cast<int>(std::lround(r * std::sin(a))));
  }
  cv::fillPoly(img, std::vector<std::vector<cv::Point>>{star}, p.secondary, cv::LINE_AA);
  cv::circle(img, centre, std::max(2, radius / 6), p.accent, cv::FILLED, cv::LINE_AA);
  const int spokes = rand_int(rng, 0, 3);
  for (int i = 0; i < spokes; ++i) {
    const double a = rng.uniform(0.0, 2.0 * std::numbers::pi);
    const cv::Point q(centre.x + static_cast<int>(radius * std::cos(a)),
                      centre.y + static_cast<int>(radius * std::sin(a)));
    cv::line(img, centre, q, p.ink, std::max(1, radius / 12), cv::LINE_AA);
  }
}

void draw_stripes(cv::Mat& img, const cv::Rect& area, int period, int width, const cv::Scalar& colour,
                  bool vertical) {
  const cv::Rect a = area & cv::Rect(0, 0, img.cols, img.rows);
  if (vertical) {
    for (int x = a.x; x < a.x + a.width; x += period)
      cv::rectangle(img, cv::Rect(x, a.y, std::min(width, a.x + a.width - x), a.height), colour, cv::FILLED);
  } else {
    for (int y = a.y; y < a.y + a.height; y += period)
      cv::rectangle(img, cv::Rect(a.x, y, a.width, std::min(width, a.y + a.height - y)), colour, cv::FILLED);
  }
}

void draw_checker(cv::Mat& img, const cv::Rect& area, int cell, const cv::Scalar& a, const cv::Scalar& b) {
  const cv::Rect r = area & cv::Rect(0, 0, img.cols, img.rows);
  for (int y = r.y, j = 0; y < r.y + r.height; y += cell, ++j)
    for (int x = r.x, i = 0; x < r.x + r.width; x += cell, ++i)
      cv::rectangle(img, cv::Rect(x, y, cell, cell) & r, ((i + j) % 2) ? a : b, cv::FILLED);
}

void draw_blobs(cv::Mat& img, Rng& rng, const cv::Rect& area, int count, int min_r, int max_r,
                const Palette& p) {
  cv::Mat roi = img(area & cv::Rect(0, 0, img.cols, img.rows));
  for (int i = 0; i < count; ++i) {
    const cv::Point c(rand_int(rng, 0, roi.cols - 1), rand_int(rng, 0, roi.rows - 1));
    const cv::Size axes(rand_int(rng, min_r, max_r), rand_int(rng, min_r, max_r));
    cv::ellipse(roi, c, axes, rng.uniform(0.0, 180.0), 0, 360, pick(p, rng), cv::FILLED, cv::LINE_AA);
  }
}

void draw_scribbles(cv::Mat& img, Rng& rng, const cv::Rect& area, int count, int max_len,
                    const cv::Scalar& colour, int thickness) {
  cv::Mat roi = img(area & cv::Rect(0, 0, img.cols, img.rows));
  for (int i = 0; i < count; ++i) {
    const cv::Point a(rand_int(rng, 0, roi.cols - 1), rand_int(rng, 0, roi.rows - 1));
    const cv::Point b(a.x + rand_int(rng, -max_len, max_len), a.y + rand_int(rng, -max_len, max_len));
    cv::line(roi, a, b, colour, thickness, cv::LINE_AA);
  }
}

void draw_barcode(cv::Mat& img, Rng& rng, const cv::Rect& area) {
  cv::rectangle(img, area, cv::Scalar(250, 250, 250), cv::FILLED);
  int x = area.x + 3;
  while (x < area.x + area.width - 3) {
    const int w = rand_int(rng, 1, 4);
    if (rng.bernoulli(0.55))
      cv::rectangle(img, cv::Rect(x, area.y + 3, w, area.height - 6), cv::Scalar(10, 10, 10), cv::FILLED);
    x += w;
  }
}

void add_grain(cv::Mat& img, Rng& rng, double amount) {
  for (int y = 0; y < img.rows; ++y) {
    auto* row = img.ptr<cv::Vec3b>(y);
    for (int x = 0; x < img.cols; ++x) {
      const int d = static_cast<int>(std::lround(rng.uniform(-amount, amount)));
      for (int c = 0; c < 3; ++c) row[x][c] = cv::saturate_cast<uchar>(row[x][c] + d);
    }
  }
}

void add_mottle(cv::Mat& img, Rng& rng, int cells, double amplitude) {
  cv::Mat field(cells, cells, CV_32F);
  for (int y = 0; y < cells; ++y)
    for (int x = 0; x < cells; ++x) field.at<float>(y, x) = static_cast<float>(rng.uniform(-1.0, 1.0));
  cv::Mat big;
  cv::resize(field, big, img.size(), 0, 0, cv::INTER_CUBIC);
  for (int y = 0; y < img.rows; ++y) {
    auto* row = img.ptr<cv::Vec3b>(y);
    const float* f = big.ptr<float>(y);
    for (int x = 0; x < img.cols; ++x) {
      const double k = 1.0 + amplitude * f[x];
      for (int c = 0; c < 3; ++c) row[x][c] = cv::saturate_cast<uchar>(row[x][c] * k);
    }
  }
}

}  // namespace smartobj::sim::textures
