#include "sim/output/map_picture.hpp"

#include <cmath>
#include <stdexcept>

#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>

namespace smartobj::sim::output {

namespace {

constexpr int kMargin = 40;
constexpr int kLegend = 120;

class Canvas {
 public:
  Canvas(const scenario::Bounds& b, double ppm) : bounds_(b), ppm_(ppm) {
    const int w = static_cast<int>(std::ceil((b.max.x - b.min.x) * ppm)) + 2 * kMargin;
    const int h = static_cast<int>(std::ceil((b.max.y - b.min.y) * ppm)) + 2 * kMargin + kLegend;
    image_ = cv::Mat(h, w, CV_8UC3, cv::Scalar(255, 255, 255));
  }
  // World y grows up; image rows grow down.
  cv::Point px(double x, double y) const {
    return {kMargin + static_cast<int>(std::lround((x - bounds_.min.x) * ppm_)),
            kMargin + static_cast<int>(std::lround((bounds_.max.y - y) * ppm_))};
  }
  cv::Point px(const core::common::Point2D& p) const { return px(p.x, p.y); }
  int length(double metres) const { return std::max(1, static_cast<int>(std::lround(metres * ppm_))); }
  cv::Mat& image() { return image_; }
  int legend_top() const { return image_.rows - kLegend + 10; }

  void rotated_rect(const core::common::Pose2D& c, double sx, double sy, const cv::Scalar& fill,
                    const cv::Scalar& edge) {
    std::vector<cv::Point> corners;
    for (const auto& [lx, ly] : {std::pair{-sx / 2, -sy / 2}, {sx / 2, -sy / 2}, {sx / 2, sy / 2}, {-sx / 2, sy / 2}})
      corners.push_back(px(c.transform({lx, ly})));
    cv::fillConvexPoly(image_, corners, fill, cv::LINE_AA);
    cv::polylines(image_, corners, true, edge, 1, cv::LINE_AA);
  }

 private:
  scenario::Bounds bounds_;
  double ppm_;
  cv::Mat image_;
};

void draw_text(cv::Mat& img, const std::string& text, cv::Point at, double scale, const cv::Scalar& color) {
  cv::putText(img, text, at, cv::FONT_HERSHEY_SIMPLEX, scale, color, 1, cv::LINE_AA);
}

}  // namespace

cv::Mat draw_map(const MapContent& content, double pixels_per_m) {
  if (!content.scenario) throw std::invalid_argument("draw_map: no scenario");
  const scenario::Scenario& s = *content.scenario;
  Canvas canvas(s.bounds, pixels_per_m);
  cv::Mat& img = canvas.image();

  cv::rectangle(img, canvas.px(s.bounds.min.x, s.bounds.max.y), canvas.px(s.bounds.max.x, s.bounds.min.y),
                cv::Scalar(246, 246, 246), cv::FILLED);
  for (const auto& f : s.furniture)
    canvas.rotated_rect(f.pose, f.size_x_m, f.size_y_m, cv::Scalar(190, 215, 235), cv::Scalar(120, 150, 180));
  for (const auto& w : s.walls) {
    const std::size_t n = w.closed ? w.points.size() : w.points.size() - 1;
    for (std::size_t k = 0; k < n; ++k)
      cv::line(img, canvas.px(w.points[k]), canvas.px(w.points[(k + 1) % w.points.size()]), cv::Scalar(60, 60, 60),
               canvas.length(w.thickness_m), cv::LINE_AA);
  }
  for (const auto& o : s.objects) {
    const cv::Scalar fill = o.is_smart() ? cv::Scalar(60, 140, 255) : cv::Scalar(170, 170, 170);
    if (o.shape == scenario::Shape::kCylinder)
      cv::circle(img, canvas.px(o.pose.x, o.pose.y), canvas.length(o.size_x_m / 2), fill, cv::FILLED, cv::LINE_AA);
    else
      canvas.rotated_rect(o.pose, o.size_x_m, o.size_y_m, fill, fill * 0.7);
    if (o.is_smart())
      draw_text(img, std::to_string(*o.mote_id), canvas.px(o.pose.x, o.pose.y) + cv::Point(6, -6), 0.45,
                cv::Scalar(0, 70, 200));
  }
  for (const auto& cloud : content.particle_clouds)
    for (const auto& p : cloud) cv::circle(img, canvas.px(p), 1, cv::Scalar(200, 120, 200), cv::FILLED);
  for (const auto& layer : content.paths) {
    std::vector<cv::Point> pts;
    pts.reserve(layer.path.size());
    for (const auto& sp : layer.path) pts.push_back(canvas.px(sp.pose.x, sp.pose.y));
    if (pts.size() >= 2) cv::polylines(img, pts, false, layer.color, 2, cv::LINE_AA);
  }
  for (const auto& m : content.motes) {
    // 3-sigma ellipse from the covariance's eigen-decomposition.
    const double tr = m.cov_xx + m.cov_yy, det = m.cov_xx * m.cov_yy - m.cov_xy * m.cov_xy;
    const double disc = std::sqrt(std::max(0.0, tr * tr / 4 - det));
    const double l1 = tr / 2 + disc, l2 = std::max(0.0, tr / 2 - disc);
    const double angle = 0.5 * std::atan2(2 * m.cov_xy, m.cov_xx - m.cov_yy);
    const cv::Size axes(canvas.length(3 * std::sqrt(l1)), canvas.length(3 * std::sqrt(l2)));
    cv::ellipse(img, canvas.px(m.mean), axes, -angle * 180.0 / M_PI, 0, 360, cv::Scalar(200, 0, 200), 1, cv::LINE_AA);
    cv::drawMarker(img, canvas.px(m.mean), cv::Scalar(200, 0, 200), cv::MARKER_CROSS, 10, 2);
    draw_text(img, m.label, canvas.px(m.mean) + cv::Point(6, 14), 0.4, cv::Scalar(150, 0, 150));
  }
  for (const auto& l : content.labels) {
    const cv::Scalar colour = l.correct ? cv::Scalar(40, 160, 40) : cv::Scalar(30, 30, 220);
    cv::drawMarker(img, canvas.px(l.position), colour, cv::MARKER_DIAMOND, 12, 2, cv::LINE_AA);
    draw_text(img, l.label, canvas.px(l.position) + cv::Point(8, -8), 0.42, colour);
  }

  int y = canvas.legend_top();
  draw_text(img, content.title, {kMargin, y}, 0.5, cv::Scalar(0, 0, 0));
  int x = kMargin;
  y += 24;
  for (const auto& layer : content.paths) {
    cv::line(img, {x, y - 4}, {x + 24, y - 4}, layer.color, 2, cv::LINE_AA);
    draw_text(img, layer.label, {x + 30, y}, 0.45, cv::Scalar(0, 0, 0));
    x += 40 + 9 * static_cast<int>(layer.label.size());
  }
  y += 22;
  cv::circle(img, {kMargin + 10, y - 4}, 5, cv::Scalar(60, 140, 255), cv::FILLED);
  draw_text(img, "smart object (mote id)", {kMargin + 24, y}, 0.45, cv::Scalar(0, 0, 0));
  cv::circle(img, {kMargin + 230, y - 4}, 5, cv::Scalar(170, 170, 170), cv::FILLED);
  draw_text(img, "dummy object", {kMargin + 244, y}, 0.45, cv::Scalar(0, 0, 0));
  cv::drawMarker(img, {kMargin + 380, y - 4}, cv::Scalar(200, 0, 200), cv::MARKER_CROSS, 10, 2);
  draw_text(img, "mote estimate, 3-sigma", {kMargin + 394, y}, 0.45, cv::Scalar(0, 0, 0));
  return img;
}

void write_map_png(const MapContent& content, const std::string& path) {
  if (!cv::imwrite(path, draw_map(content))) throw std::runtime_error("cannot write " + path);
}

}  // namespace smartobj::sim::output
