#include "core/ranging/calibration_table.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <string>

namespace smartobj::core::ranging {
namespace {

std::string error_of(const std::string& text) {
  try {
    CalibrationTable::from_csv_text(text, "cal.csv");
  } catch (const CalibrationError& e) {
    return e.what();
  }
  return "";
}

TEST(CalibrationTable, InterpolatesLinearlyAndClampsAtEnds) {
  const auto t = CalibrationTable::from_csv_text("# measured in the lab\ndistance_m,sigma_m\n1,0.2\n3,0.6\n\n5, 1.4\n", "cal.csv");
  ASSERT_EQ(t.rows().size(), 3u);
  EXPECT_DOUBLE_EQ(t.sigma_at(1.0), 0.2);
  EXPECT_NEAR(t.sigma_at(2.0), 0.4, 1e-12);
  EXPECT_NEAR(t.sigma_at(4.5), 1.2, 1e-12);
  EXPECT_DOUBLE_EQ(t.sigma_at(0.1), 0.2);   // clamped below
  EXPECT_DOUBLE_EQ(t.sigma_at(50.0), 1.4);  // clamped above
}

TEST(CalibrationTable, ErrorsNameFileAndLine) {
  EXPECT_EQ(error_of(""), "cal.csv:0: expected header 'distance_m,sigma_m', file is empty");
  EXPECT_NE(error_of("dist,sigma\n1,2\n").find("cal.csv:1: expected header"), std::string::npos);
  EXPECT_NE(error_of("distance_m,sigma_m\n1,0.2\nabc,0.3\n").find("cal.csv:3: expected distance_m"), std::string::npos);
  EXPECT_NE(error_of("distance_m,sigma_m\n1,-0.2\n").find("cal.csv:2: expected sigma_m as a number > 0"), std::string::npos);
  EXPECT_NE(error_of("distance_m,sigma_m\n1,0.2,7\n").find("cal.csv:2: expected two comma-separated"), std::string::npos);
  EXPECT_NE(error_of("distance_m,sigma_m\n2,0.2\n1,0.3\n").find("cal.csv:3: expected distance_m greater"), std::string::npos);
  EXPECT_NE(error_of("distance_m,sigma_m\n").find("expected at least one data row"), std::string::npos);
  EXPECT_THROW(CalibrationTable::from_csv_file("tests/core/ranging/does_not_exist.csv"), CalibrationError);
}

TEST(CalibrationTable, AnalyticTableFollowsFirstOrderPropagation) {
  const PathLossModel m;
  const auto t = CalibrationTable::analytic(m, 4.0);
  // sigma_d = d ln10 sigma_dB / (10 n_p): 5 m at 4 dB -> 2.3026 m.
  EXPECT_NEAR(t.sigma_at(5.0), 5.0 * std::numbers::ln10 * 4.0 / 20.0, 1e-9);
  EXPECT_NEAR(t.sigma_at(5.1), 5.1 * std::numbers::ln10 * 4.0 / 20.0, 1e-9);  // exact: linear in d
}

TEST(CalibrationTable, FromRowsValidates) {
  EXPECT_THROW(CalibrationTable::from_rows({}, "cfg"), CalibrationError);
  EXPECT_THROW(CalibrationTable::from_rows({{1, 0.1}, {1, 0.2}}, "cfg"), CalibrationError);
  EXPECT_NO_THROW(CalibrationTable::from_rows({{1, 0.1}, {2, 0.2}}, "cfg"));
}

}  // namespace
}  // namespace smartobj::core::ranging
