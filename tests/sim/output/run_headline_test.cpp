#include "sim/output/run_headline.hpp"

#include <gtest/gtest.h>

namespace smartobj::sim::output {
namespace {

output::RunRecord record_with(nlohmann::ordered_json metrics) {
  output::RunRecord r;
  r.metrics = std::move(metrics);
  r.setup_wall_time_s = 2.04;
  r.wall_time_s = 11.5;
  return r;
}

TEST(RunHeadline, AMissionSaysObjectsLabelledRightFalseLabelsErrorsAndWhereTheWallTimeWent) {
  const auto r = record_with({{"sim_time_s", 338.2},
                              {"mission",
                               {{"objects", 8}, {"correct", 7}, {"false_labels", 1},
                                {"mean_coarse_error_m", 0.4049}, {"mean_refined_error_m", 0.1}}}});
  EXPECT_EQ(run_headline(r, 0.46),
            "7 of 8 objects recognised on their own motes, 1 false label; mean error by radio 0.40 m, by camera "
            "0.10 m; 338.2 s simulated in 14.0 s wall (set-up 2.0 s, simulation 11.5 s, writing 0.5 s)");
}

TEST(RunHeadline, ARunWithoutAMissionSaysMotesMappedAndNullErrorsAreNone) {
  const auto r = record_with({{"sim_time_s", 60.0},
                              {"slam", {{"motes_heard", 3}, {"motes_initialised", 0}, {"mote_mean_error_m", nullptr}}}});
  EXPECT_EQ(run_headline(r, 0.0),
            "0 of 3 motes heard mapped, mean error none; 60.0 s simulated in 13.5 s wall (set-up 2.0 s, simulation "
            "11.5 s, writing 0.0 s)");
}

}  // namespace
}  // namespace smartobj::sim::output
