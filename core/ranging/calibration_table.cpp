#include "core/ranging/calibration_table.hpp"

#include <cassert>
#include <charconv>
#include <cmath>
#include <fstream>
#include <numbers>
#include <sstream>
#include <string_view>

#include "core/common/quoted_value.hpp"

namespace smartobj::core::ranging {
namespace {

std::string_view trim(std::string_view s) {
  while (!s.empty() && (s.front() == ' ' || s.front() == '\t' || s.front() == '\r')) s.remove_prefix(1);
  while (!s.empty() && (s.back() == ' ' || s.back() == '\t' || s.back() == '\r')) s.remove_suffix(1);
  return s;
}

bool parse_double(std::string_view s, double& out) {
  s = trim(s);
  if (s.empty()) return false;
  const auto* end = s.data() + s.size();
  const auto res = std::from_chars(s.data(), end, out);
  return res.ec == std::errc() && res.ptr == end && std::isfinite(out);
}

[[noreturn]] void fail(const std::string& where, std::size_t line, const std::string& what) {
  throw CalibrationError(where + ":" + std::to_string(line) + ": " + what);
}

}  // namespace

CalibrationTable::CalibrationTable(std::vector<CalibrationRow> rows) : rows_(std::move(rows)) {
  assert(!rows_.empty());
  for (std::size_t i = 0; i < rows_.size(); ++i) {
    assert(rows_[i].sigma_m > 0.0 && rows_[i].distance_m >= 0.0);
    assert(i == 0 || rows_[i].distance_m > rows_[i - 1].distance_m);
  }
}

CalibrationTable CalibrationTable::from_rows(std::vector<CalibrationRow> rows, const std::string& where) {
  if (rows.empty()) throw CalibrationError(where + ": calibration table has no rows");
  for (std::size_t i = 0; i < rows.size(); ++i) {
    if (!(rows[i].sigma_m > 0.0) || !(rows[i].distance_m >= 0.0))
      throw CalibrationError(where + ": row " + std::to_string(i + 1) + ": expected distance_m >= 0 and sigma_m > 0");
    if (i > 0 && !(rows[i].distance_m > rows[i - 1].distance_m))
      throw CalibrationError(where + ": row " + std::to_string(i + 1) + ": distances must be strictly increasing");
  }
  return CalibrationTable(std::move(rows));
}

CalibrationTable CalibrationTable::from_csv_text(const std::string& text, const std::string& source_name) {
  std::istringstream in(text);
  std::string line;
  std::size_t line_no = 0;
  bool header_seen = false;
  std::vector<CalibrationRow> rows;
  while (std::getline(in, line)) {
    ++line_no;
    const std::string_view t = trim(line);
    if (t.empty() || t.front() == '#') continue;
    if (!header_seen) {
      if (t != "distance_m,sigma_m") fail(source_name, line_no, "expected header 'distance_m,sigma_m', got " + core::common::quoted_value(t));
      header_seen = true;
      continue;
    }
    const auto comma = t.find(',');
    if (comma == std::string_view::npos || t.find(',', comma + 1) != std::string_view::npos)
      fail(source_name, line_no, "expected two comma-separated numbers 'distance_m,sigma_m', got " + core::common::quoted_value(t));
    CalibrationRow row;
    if (!parse_double(t.substr(0, comma), row.distance_m) || row.distance_m < 0.0)
      fail(source_name, line_no, "expected distance_m as a number >= 0, got " + core::common::quoted_value(trim(t.substr(0, comma))));
    if (!parse_double(t.substr(comma + 1), row.sigma_m) || row.sigma_m <= 0.0)
      fail(source_name, line_no, "expected sigma_m as a number > 0, got " + core::common::quoted_value(trim(t.substr(comma + 1))));
    if (!rows.empty() && row.distance_m <= rows.back().distance_m)
      fail(source_name, line_no, "expected distance_m greater than the previous row's (" + std::to_string(rows.back().distance_m) + ")");
    rows.push_back(row);
  }
  if (!header_seen) fail(source_name, line_no, "expected header 'distance_m,sigma_m', file is empty");
  if (rows.empty()) fail(source_name, line_no, "expected at least one data row after the header");
  return CalibrationTable(std::move(rows));
}

CalibrationTable CalibrationTable::from_csv_file(const std::string& path) {
  std::ifstream f(path);
  if (!f) throw CalibrationError(path + ":0: cannot open calibration file");
  std::ostringstream ss;
  ss << f.rdbuf();
  return from_csv_text(ss.str(), path);
}

double analytic_range_sigma(const PathLossModel& model, double distance_m, double sigma_db) {
  return distance_m * std::numbers::ln10 * sigma_db / (10.0 * model.n_p);
}

CalibrationTable CalibrationTable::analytic(const PathLossModel& model, double sigma_db, double min_m, double max_m,
                                            double step_m) {
  assert(sigma_db > 0.0 && min_m > 0.0 && max_m > min_m && step_m > 0.0);
  std::vector<CalibrationRow> rows;
  const auto n = static_cast<int>(std::floor((max_m - min_m) / step_m + 1e-9));
  for (int i = 0; i <= n; ++i) {
    const double d = min_m + step_m * i;
    rows.push_back({d, analytic_range_sigma(model, d, sigma_db)});
  }
  return CalibrationTable(std::move(rows));
}

double CalibrationTable::sigma_at(double distance_m) const {
  if (distance_m <= rows_.front().distance_m) return rows_.front().sigma_m;
  if (distance_m >= rows_.back().distance_m) return rows_.back().sigma_m;
  std::size_t lo = 0, hi = rows_.size() - 1;
  while (hi - lo > 1) {
    const std::size_t mid = (lo + hi) / 2;
    (rows_[mid].distance_m <= distance_m ? lo : hi) = mid;
  }
  const auto& a = rows_[lo];
  const auto& b = rows_[hi];
  const double t = (distance_m - a.distance_m) / (b.distance_m - a.distance_m);
  return a.sigma_m + t * (b.sigma_m - a.sigma_m);
}

}  // namespace smartobj::core::ranging
