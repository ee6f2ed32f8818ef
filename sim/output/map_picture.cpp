#include "sim/output/map_picture.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <stdexcept>

#include <opencv2/imgproc.hpp>

#include "sim/output/map_legend.hpp"
#include "sim/output/picture_encoding.hpp"
#include "sim/output/picture_text.hpp"

namespace smartobj::sim::output {

namespace {

using core::common::Point2D;

const cv::Scalar kSmartFill(60, 140, 255), kDummyFill(170, 170, 170), kFurnitureFill(190, 215, 235);
const cv::Scalar kWallColour(60, 60, 60), kMoteColour(200, 0, 200), kParticleColour(200, 120, 200);
const cv::Scalar kLabelRight(40, 160, 40), kLabelWrong(30, 30, 220), kAxisColour(90, 90, 90);
constexpr double kArrowLength_m = 0.45;

// Every entry the legend can hold for `content`: the cell width and the legend's height follow from all of
// them, whether drawn or not, so that a video's frames keep one size.
std::vector<LegendEntry> possible_entries(const MapContent& c) {
  std::vector<LegendEntry> all;
  for (const auto& p : c.paths) all.push_back({p.label, LegendSymbol::kLine, p.color});
  for (const auto& p : c.poses) all.push_back({p.label, LegendSymbol::kArrow, p.color});
  all.push_back({"wall", LegendSymbol::kWall, kWallColour});
  all.push_back({"furniture", LegendSymbol::kBox, kFurnitureFill});
  all.push_back({"smart object (mote id)", LegendSymbol::kDisc, kSmartFill});
  all.push_back({"dummy object", LegendSymbol::kDisc, kDummyFill});
  all.push_back({"particle cloud", LegendSymbol::kDots, kParticleColour});
  all.push_back({"mote estimate, 3-sigma ellipse", LegendSymbol::kCross, kMoteColour});
  all.push_back({"label on its mote's object", LegendSymbol::kDiamond, kLabelRight});
  all.push_back({"label elsewhere", LegendSymbol::kDiamond, kLabelWrong});
  return all;
}

class MapPainter {
 public:
  MapPainter(const MapContent& c, double ppm)
      : content_(c),
        catalogue_(possible_entries(c)),
        layout_(c.view ? *c.view : map_view(c), ppm, static_cast<int>(catalogue_.size()), legend_entry_width(catalogue_)),
        img_(layout_.image_size(), CV_8UC3, cv::Scalar(255, 255, 255)),
        plot_(img_(layout_.plot())),
        plot_area_(0, 0, plot_.cols, plot_.rows) {}

  cv::Mat paint(MapPictureInfo* info) {
    const scenario::Scenario& s = *content_.scenario;
    cv::rectangle(plot_, px(s.bounds.min.x, s.bounds.max.y), px(s.bounds.max.x, s.bounds.min.y), cv::Scalar(246, 246, 246),
                  cv::FILLED);
    draw_axes();
    draw_plan(s);
    draw_estimates();
    cv::rectangle(img_, layout_.plot(), kAxisColour, 1);  // last: over whatever reaches the plot's edge
    text(content_.title, layout_.title_origin(), 0.5, cv::Scalar(0, 0, 0), whole());
    const ScaleBar bar = choose_scale_bar(layout_.pixels_per_m(), layout_.plot().width);
    const cv::Rect bar_px = draw_scale_bar(img_, layout_.scale_bar_cell(), bar);
    for (std::size_t k = 0; k < drawn_.size(); ++k)
      draw_legend_entry(img_, layout_.legend_cell(static_cast<int>(k)), drawn_[k]);
    if (info) {
      info->legend.clear();
      for (const auto& e : drawn_) info->legend.push_back(e.text);
      info->scale_bar = bar;
      info->scale_bar_px = bar_px;
      info->text_boxes = text_boxes_;
      info->plot = layout_.plot();
    }
    return img_;
  }

 private:
  cv::Rect whole() const { return {0, 0, img_.cols, img_.rows}; }

  // A point of the world on the plot's sub-image.
  cv::Point px(double x, double y) const { return layout_.px(x, y) - layout_.plot().tl(); }
  cv::Point px(const core::common::Point2D& p) const { return px(p.x, p.y); }

  void text(const std::string& t, cv::Point at, double scale, const cv::Scalar& colour, const cv::Rect& area) {
    text_boxes_.push_back(draw_text_inside(img_, t, at, scale, colour, area));
  }
  // A label beside a world point, kept on the plot.
  void plot_text(const std::string& t, cv::Point at, double scale, const cv::Scalar& colour) {
    text_boxes_.push_back(draw_text_inside(plot_, t, at, scale, colour, plot_area_) + layout_.plot().tl());
  }

  // The first time a kind is drawn, its legend entry is listed.
  void drawn(const std::string& entry_text) {
    for (const auto& e : drawn_)
      if (e.text == entry_text) return;
    for (const auto& e : catalogue_)
      if (e.text == entry_text) return drawn_.push_back(e);
  }

  void rotated_rect(const core::common::Pose2D& c, double sx, double sy, const cv::Scalar& fill, const cv::Scalar& edge) {
    std::vector<cv::Point> corners;
    for (const auto& [lx, ly] : {std::pair{-sx / 2, -sy / 2}, {sx / 2, -sy / 2}, {sx / 2, sy / 2}, {-sx / 2, sy / 2}})
      corners.push_back(px(c.transform({lx, ly})));
    cv::fillConvexPoly(plot_, corners, fill, cv::LINE_AA);
    cv::polylines(plot_, corners, true, edge, 1, cv::LINE_AA);
  }

  void draw_axes() {
    const cv::Rect plot = layout_.plot();
    const scenario::Bounds& v = layout_.view();
    const double step = layout_.tick_step_m();
    const int bottom = plot.y + plot.height - 1;
    for (double x = std::ceil(v.min.x / step - 1e-9) * step; x <= v.max.x + 1e-9; x += step) {
      const int col = layout_.px(x, 0).x;
      cv::line(img_, {col, bottom}, {col, bottom + 5}, kAxisColour, 1);
      const std::string t = tick_text(x);
      text(t, {col - text_box(t, {0, 0}, 0.4).width / 2, bottom + 19}, 0.4, kAxisColour, whole());
    }
    for (double y = std::ceil(v.min.y / step - 1e-9) * step; y <= v.max.y + 1e-9; y += step) {
      const int row = layout_.px(0, y).y;
      cv::line(img_, {plot.x - 5, row}, {plot.x, row}, kAxisColour, 1);
      const std::string t = tick_text(y);
      text(t, {plot.x - 8 - text_box(t, {0, 0}, 0.4).width, row + 5}, 0.4, kAxisColour, whole());
    }
    text("x (m)", {plot.x + plot.width - text_box("x (m)", {0, 0}, 0.4).width, bottom + 36}, 0.4, kAxisColour, whole());
    text("y (m)", {plot.x - 8 - text_box("y (m)", {0, 0}, 0.4).width, plot.y - 6}, 0.4, kAxisColour, whole());
  }

  static std::string tick_text(double m) {
    char t[32];
    std::snprintf(t, sizeof t, "%g", std::abs(m) < 1e-9 ? 0.0 : m);
    return t;
  }

  void draw_plan(const scenario::Scenario& s) {
    for (const auto& f : s.furniture) {
      rotated_rect(f.pose, f.size_x_m, f.size_y_m, kFurnitureFill, cv::Scalar(120, 150, 180));
      drawn("furniture");
    }
    for (const auto& w : s.walls) {
      const std::size_t n = w.closed ? w.points.size() : w.points.size() - 1;
      for (std::size_t k = 0; k < n; ++k)
        cv::line(plot_, px(w.points[k]), px(w.points[(k + 1) % w.points.size()]), kWallColour,
                 layout_.length(w.thickness_m), cv::LINE_AA);
      drawn("wall");
    }
    for (const auto& o : s.objects) {
      const cv::Scalar fill = o.is_smart() ? kSmartFill : kDummyFill;
      if (o.shape == scenario::Shape::kCylinder)
        cv::circle(plot_, px(o.pose.x, o.pose.y), layout_.length(o.size_x_m / 2), fill, cv::FILLED, cv::LINE_AA);
      else
        rotated_rect(o.pose, o.size_x_m, o.size_y_m, fill, fill * 0.7);
      drawn(o.is_smart() ? "smart object (mote id)" : "dummy object");
      if (o.is_smart())
        plot_text(std::to_string(*o.mote_id), px(o.pose.x, o.pose.y) + cv::Point(6, -6), 0.45, cv::Scalar(0, 70, 200));
    }
  }

  void draw_estimates() {
    for (const auto& cloud : content_.particle_clouds) {
      bool any = false;
      for (const auto& p : cloud) {
        const cv::Point at = px(p);
        if (!plot_area_.contains(at)) continue;  // outside the view (particles do not widen it)
        cv::circle(plot_, at, 1, kParticleColour, cv::FILLED);
        any = true;
      }
      if (any) drawn("particle cloud");
    }
    for (const auto& layer : content_.paths) {
      std::vector<cv::Point> pts;
      pts.reserve(layer.path.size());
      for (const auto& sp : layer.path) pts.push_back(px(sp.pose.x, sp.pose.y));
      if (pts.size() >= 2) cv::polylines(plot_, pts, false, layer.color, 2, cv::LINE_AA);
      if (!pts.empty()) drawn(layer.label);
    }
    for (const auto& p : content_.poses) {
      const cv::Point from = px(p.pose.x, p.pose.y);
      const cv::Point to = px(p.pose.x + kArrowLength_m * std::cos(p.pose.theta),
                                      p.pose.y + kArrowLength_m * std::sin(p.pose.theta));
      cv::circle(plot_, from, 4, p.color, cv::FILLED, cv::LINE_AA);
      cv::arrowedLine(plot_, from, to, p.color, 2, cv::LINE_AA, 0, 0.35);
      drawn(p.label);
    }
    for (const auto& m : content_.motes) {
      // 3-sigma ellipse from the covariance's eigen-decomposition.
      const double tr = m.cov_xx + m.cov_yy, det = m.cov_xx * m.cov_yy - m.cov_xy * m.cov_xy;
      const double disc = std::sqrt(std::max(0.0, tr * tr / 4 - det));
      const double l1 = tr / 2 + disc, l2 = std::max(0.0, tr / 2 - disc);
      const double angle = 0.5 * std::atan2(2 * m.cov_xy, m.cov_xx - m.cov_yy);
      const cv::Size axes(layout_.length(3 * std::sqrt(l1)), layout_.length(3 * std::sqrt(l2)));
      cv::ellipse(plot_, px(m.mean), axes, -angle * 180.0 / M_PI, 0, 360, kMoteColour, 1, cv::LINE_AA);
      cv::drawMarker(plot_, px(m.mean), kMoteColour, cv::MARKER_CROSS, 10, 2);
      plot_text(m.label, px(m.mean) + cv::Point(6, 14), 0.4, cv::Scalar(150, 0, 150));
      drawn("mote estimate, 3-sigma ellipse");
    }
    for (const auto& l : content_.labels) {
      const cv::Scalar colour = l.correct ? kLabelRight : kLabelWrong;
      cv::drawMarker(plot_, px(l.position), colour, cv::MARKER_DIAMOND, 12, 2, cv::LINE_AA);
      plot_text(l.label, px(l.position) + cv::Point(8, -8), 0.42, colour);
      drawn(l.correct ? "label on its mote's object" : "label elsewhere");
    }
  }

  const MapContent& content_;
  std::vector<LegendEntry> catalogue_;
  MapLayout layout_;
  cv::Mat img_;
  cv::Mat plot_;  // the plot's part of img_: world drawings are clipped to it
  cv::Rect plot_area_;
  std::vector<LegendEntry> drawn_;
  std::vector<cv::Rect> text_boxes_;
};

void grow(scenario::Bounds& b, double x, double y) {
  if (!std::isfinite(x) || !std::isfinite(y)) return;
  b.min = {std::min(b.min.x, x), std::min(b.min.y, y)};
  b.max = {std::max(b.max.x, x), std::max(b.max.y, y)};
}

}  // namespace

scenario::Bounds map_view(const MapContent& c) {
  if (!c.scenario) throw std::invalid_argument("map_view: no scenario");
  scenario::Bounds view = c.scenario->bounds;
  for (const auto& layer : c.paths)
    for (const auto& sp : layer.path) grow(view, sp.pose.x, sp.pose.y);
  for (const auto& p : c.poses) {
    grow(view, p.pose.x, p.pose.y);
    grow(view, p.pose.x + kArrowLength_m * std::cos(p.pose.theta), p.pose.y + kArrowLength_m * std::sin(p.pose.theta));
  }
  for (const auto& m : c.motes) grow(view, m.mean.x, m.mean.y);
  for (const auto& l : c.labels) grow(view, l.position.x, l.position.y);
  return view;
}

cv::Mat draw_map(const MapContent& content, double pixels_per_m, MapPictureInfo* info) {
  if (!content.scenario) throw std::invalid_argument("draw_map: no scenario");
  return MapPainter(content, pixels_per_m).paint(info);
}

void write_map_png(const MapContent& content, const std::string& path) {
  const std::vector<std::uint8_t> png = encode_drawing_png(draw_map(content));
  std::ofstream out(path, std::ios::binary);
  out.write(reinterpret_cast<const char*>(png.data()), static_cast<std::streamsize>(png.size()));
  if (!out.flush()) throw std::runtime_error("cannot write " + path);
}

}  // namespace smartobj::sim::output
