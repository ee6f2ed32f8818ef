#pragma once
// Calibration table of PAPER.md section 3.1: for each measured distance, the standard deviation of the
// range obtained from eq. (1). Piecewise-linear between rows, clamped (held constant) beyond the ends:
// extrapolating a sigma that grows with distance would be a guess, holding the last measured value is
// the conservative reading of a table.
#include <stdexcept>
#include <string>
#include <vector>

#include "core/ranging/path_loss.hpp"

namespace smartobj::core::ranging {

// Raised for a malformed calibration file; what() is "<file>:<line>: <what was expected>".
class CalibrationError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

struct CalibrationRow {
  double distance_m = 0.0;
  double sigma_m = 0.0;
};

class CalibrationTable {
 public:
  // Rows must have strictly increasing distance >= 0 and sigma > 0 (asserted; use from_rows for
  // untrusted input).
  explicit CalibrationTable(std::vector<CalibrationRow> rows);

  // Validated construction; throws CalibrationError naming `where` on bad rows.
  static CalibrationTable from_rows(std::vector<CalibrationRow> rows, const std::string& where);
  // CSV with header `distance_m,sigma_m`, one row per line; '#' starts a comment line; blank lines skipped.
  static CalibrationTable from_csv_text(const std::string& text, const std::string& source_name);
  static CalibrationTable from_csv_file(const std::string& path);

  // Analytic table from log-normal shadowing: first-order propagation of sigma_dB through eq. (1),
  // sigma_d = d ln10 sigma_dB / (10 n_p), sampled at `step_m` from `min_m` to `max_m`. Used when no
  // measured table is given; it is exact to first order, so it underestimates the long tail of the
  // inverted range at large sigma_dB (see core/slam/measurement_model.hpp).
  static CalibrationTable analytic(const PathLossModel& model, double sigma_db, double min_m = 0.25,
                                   double max_m = 40.0, double step_m = 0.25);

  double sigma_at(double distance_m) const;
  const std::vector<CalibrationRow>& rows() const { return rows_; }

 private:
  std::vector<CalibrationRow> rows_;
};

// The first-order sigma of eq. (1)'s range at distance d for shadowing sigma_dB.
double analytic_range_sigma(const PathLossModel& model, double distance_m, double sigma_db);

}  // namespace smartobj::core::ranging
