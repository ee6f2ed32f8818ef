#include "core/slam/measurement_model.hpp"

#include <algorithm>

namespace smartobj::core::slam {

MeasurementPrediction predict_range(const Eigen::Vector2d& robot_xy, const Eigen::Vector2d& mote_xy) {
  MeasurementPrediction p;
  const Eigen::Vector2d delta = mote_xy - robot_xy;
  p.distance_m = delta.norm();
  p.h = p.distance_m;
  const double d = std::max(p.distance_m, kMinLinearisableDistanceM);
  p.d_mote = delta / d;
  p.d_robot = -p.d_mote;
  return p;
}

MeasurementPrediction predict_db(const Eigen::Vector2d& robot_xy, const Eigen::Vector2d& mote_xy,
                                 const ranging::PathLossModel& model) {
  MeasurementPrediction p = predict_range(robot_xy, mote_xy);
  const double d = std::max(p.distance_m, kMinLinearisableDistanceM);
  p.h = model.expected_dbm(d);
  const double slope = model.dbm_slope_per_m(d);
  p.d_mote *= slope;
  p.d_robot *= slope;
  return p;
}

const char* to_string(MeasurementDomain d) { return d == MeasurementDomain::kRange ? "range" : "db"; }

}  // namespace smartobj::core::slam
