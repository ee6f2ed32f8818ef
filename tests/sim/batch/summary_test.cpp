#include "sim/batch/summary.hpp"

#include <gtest/gtest.h>

#include <cmath>

#include "sim/batch/collect.hpp"
#include "sim/batch/plots.hpp"
#include "sim/batch/runs_table.hpp"

namespace smartobj::sim::batch {
namespace {

using json = nlohmann::json;

json metrics_of(double distance, double est1_x, bool localized2) {
  return json::parse(R"({"scenario": "t", "seed": 3, "sim_time_s": 5.0, "distance_m": )" + std::to_string(distance) +
                     R"(, "route_finished": true, "radio": {"sent": 10, "lost": null},
      "motes": [
        {"id": 1, "true_xy": [1.0, 2.0], "est_xy": [)" + std::to_string(est1_x) + R"(, 2.5], "error_m": 0.5, "init_time_s": 3.0},
        {"id": 2, "true_xy": [4.0, 0.0], "est_xy": )" + (localized2 ? "[4.0, 1.0]" : "null") +
                     R"(, "error_m": )" + (localized2 ? "1.0" : "null") + R"(, "init_time_s": null}]})");
}

TEST(Flatten, NumericLeavesDottedNullsMissingListsPerItemWithMeans) {
  const RunData r = flatten_metrics(metrics_of(7.5, 1.0, false), 3);
  std::map<std::string, Value> m(r.scalars.begin(), r.scalars.end());
  EXPECT_FALSE(m.count("seed"));
  EXPECT_FALSE(m.count("scenario"));
  EXPECT_DOUBLE_EQ(*m.at("distance_m"), 7.5);
  EXPECT_DOUBLE_EQ(*m.at("route_finished"), 1.0);
  EXPECT_DOUBLE_EQ(*m.at("radio.sent"), 10.0);
  EXPECT_FALSE(m.at("radio.lost").has_value());
  EXPECT_DOUBLE_EQ(*m.at("motes[*].error_m"), 0.5);  // the null of mote 2 is not averaged
  EXPECT_FALSE(m.count("motes.1.error_m"));           // per-item values are in items
  ASSERT_EQ(r.motes.size(), 2u);
  EXPECT_EQ(r.motes[1].id, "2");
  EXPECT_FALSE(r.motes[1].est_x.has_value());
  bool found = false;
  for (const ItemValue& iv : r.items)
    if (iv.list == "motes" && iv.item == "1" && iv.field == "true_xy.0") found = *iv.value == 1.0;
  EXPECT_TRUE(found);
}

// Ids and positions name or place an item: averaged over motes or runs they mean nothing, so they get no per-run
// mean and no row in the summary; they stay per item for the regression goldens, and Table 1 reads the positions.
TEST(Flatten, IdsAndPositionsAreKeptPerItemButNotAveraged) {
  EXPECT_FALSE(is_measurement("mote_id"));
  EXPECT_FALSE(is_measurement("true_xy.0"));
  EXPECT_FALSE(is_measurement("est_xy"));
  EXPECT_TRUE(is_measurement("error_m"));
  EXPECT_TRUE(is_measurement("radio.energy_j.0"));
  json j = metrics_of(7.5, 1.0, true);
  j["objects"] = json::parse(R"([{"name": "mug", "mote_id": 4, "recognised": true, "pose_xy": [1, 2]}])");
  const RunData r = flatten_metrics(j, 3);
  for (const auto& [key, value] : r.scalars) {
    EXPECT_EQ(key.find("_xy"), std::string::npos) << key;
    EXPECT_EQ(key.find("_id"), std::string::npos) << key;
  }
  std::map<std::string, Value> m(r.scalars.begin(), r.scalars.end());
  EXPECT_DOUBLE_EQ(*m.at("objects[*].recognised"), 1.0);
  bool mote_id_kept = false;
  for (const ItemValue& iv : r.items) mote_id_kept = mote_id_kept || (iv.list == "objects" && iv.field == "mote_id");
  EXPECT_TRUE(mote_id_kept);
  std::vector<VariantData> d(1);
  d[0].variant = {"base", {}, 0};
  d[0].runs = {r, flatten_metrics(j, 4)};
  const Summary s = summarise(d);
  ASSERT_FALSE(s.items.empty());
  for (const ItemRow& row : s.items) EXPECT_TRUE(is_measurement(row.field)) << row.list << " " << row.field;
  for (const MetricRow& row : s.metrics) EXPECT_TRUE(row.metric.find("_xy") == std::string::npos) << row.metric;
  const std::string md = to_markdown(s);
  EXPECT_EQ(md.find("true_xy"), std::string::npos);
  EXPECT_EQ(md.find("mote_id"), std::string::npos);
}

std::vector<VariantData> two_variants() {
  std::vector<VariantData> d(2);
  d[0].variant = {"base", {}, 0};
  d[1].variant = {"k=2", {{"k", "2"}}, 1};
  for (std::uint64_t seed = 1; seed <= 3; ++seed) {
    d[0].runs.push_back(flatten_metrics(metrics_of(10.0 + seed, 1.0 + 0.1 * seed, seed != 2), seed));
    d[1].runs.push_back(flatten_metrics(metrics_of(12.0 + seed, 1.0, true), seed));
  }
  return d;
}

TEST(Summary, StatisticsMissingCountsMoteTableAndPairedDifferences) {
  const Summary s = summarise(two_variants());
  const MetricRow* dist = nullptr;
  const MetricRow* lost = nullptr;
  for (const MetricRow& m : s.metrics) {
    if (m.variant == "base" && m.metric == "distance_m") dist = &m;
    if (m.variant == "base" && m.metric == "radio.lost") lost = &m;
  }
  ASSERT_TRUE(dist && lost);
  EXPECT_DOUBLE_EQ(dist->stats.mean, 12.0);
  EXPECT_DOUBLE_EQ(dist->stats.median, 12.0);
  EXPECT_EQ(lost->missing, 3u);
  EXPECT_EQ(lost->stats.n, 0u);
  // Table 1: mote 1 of base has |dx| = 0.1, 0.2, 0.3 and |dy| = 0.5; mote 2 is localised in 2 of 3 runs.
  const MoteRow* m1 = nullptr;
  const MoteRow* m2 = nullptr;
  for (const MoteRow& m : s.motes) {
    if (m.variant == "base" && m.id == "1") m1 = &m;
    if (m.variant == "base" && m.id == "2") m2 = &m;
  }
  ASSERT_TRUE(m1 && m2);
  EXPECT_NEAR(m1->abs_x.mean, 0.2, 1e-12);
  EXPECT_NEAR(m1->abs_y.mean, 0.5, 1e-12);
  EXPECT_EQ(m2->localised, 2u);
  EXPECT_EQ(m2->runs, 3u);
  // distance_m of k=2 minus base is exactly 2 on every seed: zero-width interval.
  bool diff_found = false;
  for (const DiffRow& d : s.diffs)
    if (d.metric == "distance_m") {
      diff_found = true;
      EXPECT_EQ(d.diff.n, 3u);
      EXPECT_NEAR(d.diff.mean, 2.0, 1e-12);
      EXPECT_NEAR(d.diff.ci_high - d.diff.ci_low, 0.0, 1e-9);
    }
  EXPECT_TRUE(diff_found);
}

TEST(Summary, TextIsDeterministicAndHasTheTables) {
  const std::string md = to_markdown(summarise(two_variants()));
  EXPECT_EQ(md, to_markdown(summarise(two_variants())));
  EXPECT_NE(md.find("### Mote localisation (Table 1)"), std::string::npos);
  EXPECT_NE(md.find("## Paired differences"), std::string::npos);
  EXPECT_NE(md.find("| 2 | 2 / 3 |"), std::string::npos) << md;
  const std::string csv = to_csv(summarise(two_variants()));
  EXPECT_EQ(csv.rfind("kind,variant,list,item,metric,missing,n,mean,sd,median,ci95_low,ci95_high,ci95_kind\n", 0), 0u);
  EXPECT_NE(csv.find("metric,base,,,distance_m,0,3,12,1,12,9.51586,14.4841,t_cut_at_0\n"), std::string::npos) << csv;
  EXPECT_NE(csv.find("paired_difference,k=2 - base,,,distance_m,0,3,2,0,2,2,2,t\n"), std::string::npos) << csv;
  EXPECT_NE(md.find("95 % CI: the Student t interval of the mean, cut at 0 where no value is negative"),
            std::string::npos);
  EXPECT_EQ(format_number(-0.0, false), "0");
  EXPECT_EQ(format_number(std::nan(""), true), "");
}

TEST(Plots, DataHasOnlyThePlotsWhoseDataExist) {
  const auto data = two_variants();
  const json j = json::parse(plot_data_json(data, summarise(data)));
  EXPECT_TRUE(j.contains("cdf"));
  EXPECT_TRUE(j.contains("motes"));
  EXPECT_FALSE(j.contains("sigma"));  // no varied key named like a sigma
  EXPECT_FALSE(j.contains("blur"));
}

}  // namespace
}  // namespace smartobj::sim::batch

namespace smartobj::sim::batch {
namespace {

TEST(RunsTable, OneRowPerRunWithTheUnionOfScalarColumnsAndEmptyCellsForMissingValues) {
  auto data = two_variants();
  // A metric only one run has: its column is added where it first appears, empty in the other runs.
  data[1].runs[2].scalars.emplace_back("only_here", 0.1);
  EXPECT_EQ(runs_csv(data),
            "variant,seed,distance_m,motes[*].error_m,motes[*].init_time_s,radio.lost,radio.sent,route_finished,"
            "sim_time_s,only_here\n"
            "base,1,11,0.75,3,,10,1,5,\n"
            "base,2,12,0.5,3,,10,1,5,\n"
            "base,3,13,0.75,3,,10,1,5,\n"
            "k=2,1,13,0.75,3,,10,1,5,\n"
            "k=2,2,14,0.75,3,,10,1,5,\n"
            "k=2,3,15,0.75,3,,10,1,5,0.1\n");
}

}  // namespace
}  // namespace smartobj::sim::batch

namespace smartobj::sim::batch {
namespace {

json mote_metrics(const std::vector<std::pair<int, bool>>& motes) {
  json list = json::array();
  for (const auto& [id, localised] : motes)
    list.push_back({{"id", id}, {"true_xy", {1.0 * id, 0.0}}, {"est_xy", localised ? json{1.0 * id, 0.5} : json(nullptr)}});
  return {{"motes", list}};
}

// Variant "a" localises motes 10 and 2 (listed in that order); "b" never localises 2. Placed by list position, b's
// only bar (mote 10) stood at 0, and under a's first tick label whatever the ticks' order.
TEST(Plots, MoteBarsStandAtTheSlotOfTheirMoteWhateverEachVariantLocalised) {
  std::vector<VariantData> data(2);
  data[0].variant = {"a", {}, 0};
  data[1].variant = {"b", {{"k", "2"}}, 1};
  for (std::uint64_t seed = 1; seed <= 2; ++seed) {
    data[0].runs.push_back(flatten_metrics(mote_metrics({{10, true}, {2, true}}), seed));
    data[1].runs.push_back(flatten_metrics(mote_metrics({{10, true}, {2, false}}), seed));
  }
  const json j = json::parse(plot_data_json(data, summarise(data)));
  ASSERT_EQ(j["mote_ids"], json({"2", "10"}));
  ASSERT_EQ(j["motes"]["a"].size(), 2u);
  ASSERT_EQ(j["motes"]["b"].size(), 1u);
  EXPECT_EQ(j["motes"]["b"][0]["id"], "10");
  EXPECT_EQ(j["motes"]["b"][0]["slot"], 1);
  for (const auto& [variant, rows] : j["motes"].items())
    for (const auto& r : rows) {
      const auto& ids = j["mote_ids"];
      const auto at = std::find(ids.begin(), ids.end(), r["id"]);
      ASSERT_NE(at, ids.end()) << variant;
      EXPECT_EQ(r["slot"], at - ids.begin()) << variant << " mote " << r["id"];
    }
}

}  // namespace
}  // namespace smartobj::sim::batch
