// sim/output/EVENTS.md is the event log's schema: every type a run emits, and every field of it, is on the
// page with its category; a run at the default level logs exactly the lines of a run with `all` whose
// documented category the level holds; a gzip log holds the same lines. The runs are short (the office's
// first 90 s, the small mission whole, and once more with one fault of every kind), with every category.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <map>
#include <set>
#include <sstream>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "sim/cosim/co_simulation.hpp"
#include "sim/output/run_record.hpp"
#include "sim/scenario/load_scenario.hpp"
#include "tests/support/gunzip.hpp"
#include "tests/support/slurp.hpp"
#include "tests/support/scratch_dir.hpp"

namespace smartobj::sim::output {
namespace {

namespace fs = std::filesystem;
using scenario::EventCategory;
using scenario::EventCompression;
using scenario::EventSelection;

struct DocumentedType {
  EventCategory category;
  std::set<std::string> fields;
};

struct EventsPage {
  std::set<std::string> common_fields;            // the table before the first section: t, type
  std::map<std::string, DocumentedType> types;    // "## Event types"
  std::set<std::string> fields;                   // "## Fields"
};

// The `names` in backquotes of a table cell.
std::vector<std::string> quoted_names(const std::string& cell) {
  std::vector<std::string> names;
  for (std::size_t b = cell.find('`'); b != std::string::npos; b = cell.find('`', b + 1)) {
    const std::size_t e = cell.find('`', b + 1);
    if (e == std::string::npos) break;
    names.push_back(cell.substr(b + 1, e - b - 1));
    b = e;
  }
  return names;
}

std::vector<std::string> cells(const std::string& row) {
  std::vector<std::string> out;
  std::stringstream s(row.substr(1));
  std::string cell;
  while (std::getline(s, cell, '|')) out.push_back(cell);
  return out;
}

EventsPage read_page() {
  std::ifstream in("sim/output/EVENTS.md");
  EXPECT_TRUE(in) << "sim/output/EVENTS.md";
  EventsPage page;
  std::string section, line;
  while (std::getline(in, line)) {
    if (line.rfind("## ", 0) == 0) section = line.substr(3);
    if (line.rfind("| `", 0) != 0) continue;
    const std::vector<std::string> row = cells(line);
    const std::vector<std::string> first = quoted_names(row[0]);
    if (section.empty()) page.common_fields.insert(first.begin(), first.end());
    if (section == "Fields") page.fields.insert(first.begin(), first.end());
    if (section == "Event types") {
      EXPECT_EQ(first.size(), 1u) << line;
      EXPECT_GE(row.size(), 4u) << line;
      const auto category = core::config::enum_from_name<EventCategory>(quoted_names(row[1]).at(0));
      EXPECT_TRUE(category) << "no such category: " << line;
      const std::vector<std::string> fields = quoted_names(row[3]);
      page.types[first[0]] = {category.value_or(EventCategory::kRun), {fields.begin(), fields.end()}};
    }
  }
  return page;
}

std::vector<std::string> lines_of(const std::string& text) {
  std::vector<std::string> lines;
  std::stringstream s(text);
  for (std::string l; std::getline(s, l);) lines.push_back(l);
  return lines;
}

// The run's event log as the run directory holds it.
std::string run_log(scenario::Scenario s, std::optional<double> duration_s, EventSelection events,
                    EventCompression compression, const std::string& tag) {
  s.run.outputs.events = events;
  s.run.outputs.events_compression = compression;
  s.run.outputs.map_png = false;
  cosim::CoSimulation cosim(s, {1, duration_s, "smartobj test"});
  const fs::path out = smartobj::test::temp_path("smartobj-events-doc-test-" + tag);
  write_run(cosim.run(), out.string());
  const bool gz = compression == EventCompression::kGzip;
  EXPECT_EQ(fs::exists(out / "events.jsonl"), !gz && !events.empty()) << tag;
  EXPECT_EQ(fs::exists(out / "events.jsonl.gz"), gz && !events.empty()) << tag;
  const std::string text = gz ? test::gunzip(out / "events.jsonl.gz") : test::slurp(out / "events.jsonl");
  fs::remove_all(out);
  return text;
}

void expect_documented(const EventsPage& page, const std::string& log, const std::string& what) {
  std::set<std::string> seen;
  for (const std::string& line : lines_of(log)) {
    const auto event = nlohmann::ordered_json::parse(line);
    ASSERT_GE(event.size(), 2u) << line;
    ASSERT_EQ(event.begin().key(), "t") << line;
    ASSERT_EQ(std::next(event.begin()).key(), "type") << line;
    const std::string type = event["type"];
    if (!seen.insert(type).second) continue;
    const auto doc = page.types.find(type);
    ASSERT_NE(doc, page.types.end()) << what << ": type '" << type << "' is not in sim/output/EVENTS.md";
    for (const auto& [key, value] : event.items()) {
      if (page.common_fields.count(key)) continue;
      EXPECT_TRUE(doc->second.fields.count(key)) << what << ": field '" << key << "' of '" << type << "' is not in its row";
      EXPECT_TRUE(page.fields.count(key)) << what << ": field '" << key << "' is not in the page's field table";
    }
  }
  EXPECT_GT(seen.size(), 5u) << what << ": too few types to prove anything";
}

TEST(EventsDoc, EveryEmittedTypeAndFieldIsDocumentedAndEachLevelLogsItsDocumentedCategories) {
  const EventsPage page = read_page();
  ASSERT_EQ(page.common_fields, (std::set<std::string>{"t", "type"}));
  ASSERT_GT(page.types.size(), 20u);
  for (const auto& [type, doc] : page.types)
    for (const std::string& f : doc.fields) EXPECT_TRUE(page.fields.count(f)) << type << "." << f << " has no row";

  const scenario::Scenario office = scenario::load_scenario("scenarios/office.yaml");
  const std::string all = run_log(office, 90.0, EventSelection::all(), EventCompression::kNone, "all");
  expect_documented(page, all, "office, 90 s");
  const scenario::Scenario small = scenario::load_scenario("scenarios/mission_small.yaml");
  const std::string mission = run_log(small, std::nullopt, EventSelection::all(), EventCompression::kNone, "mission");
  expect_documented(page, mission, "mission_small");
  EXPECT_NE(mission.find("\"type\":\"mission_complete\""), std::string::npos);
  // Every kind of fault at once, the camera out from the start: each logs what its kind has.
  const scenario::Scenario faulty = scenario::load_scenario_from_string(
      "base: scenarios/mission_small.yaml\n"
      "faults:\n"
      "  - {kind: mote_off, at_s: 2, until_s: 6, mote: shoe_box}\n"
      "  - {kind: tx_power, at_s: 1, until_s: 8, mote: cereal_box, tx_power_dbm: -10}\n"
      "  - {kind: interference, at_s: 3, until_s: 5, loss_rate: 0.3, area: {min: [0, 0], max: [6, 5]}}\n"
      "  - {kind: camera_outage, at_s: 0}\n"
      "  - {kind: kidnap, at_s: 10, to: {x: 3, y: 2.5}}\n"
      "  - {kind: slippery_floor, at_s: 0, until_s: 20, area: {min: [0.5, 0.5], max: [1.5, 1.5]}, slip: 0.1}\n"
      "  - {kind: blocked_passage, at_s: 12, until_s: 14, area: {min: [5, 4.2], max: [5.5, 4.7]}}\n"
      "  - {kind: object_moved, at_s: 15, object: carton, to: {x: 2.6, y: 0.5}}\n"
      "  - {kind: battery, at_s: 0, mote: cereal_box, capacity_j: 0.5}\n",
      "faults.yaml");
  const std::string faults = run_log(faulty, std::nullopt, EventSelection::all(), EventCompression::kNone, "faults");
  expect_documented(page, faults, "mission_small with faults");
  for (const char* type : {"fault_start", "fault_end", "mission_camera_silent"})
    EXPECT_NE(faults.find(std::string("\"type\":\"") + type + "\""), std::string::npos) << type;

  // The default level is the lines of `all` whose documented category it holds, in the same order.
  std::string expected;
  for (const std::string& line : lines_of(all))
    if (EventSelection::standard().has(page.types.at(nlohmann::json::parse(line)["type"]).category)) expected += line + "\n";
  const std::string standard = run_log(office, 90.0, EventSelection::standard(), EventCompression::kNone, "default");
  EXPECT_EQ(standard, expected);
  EXPECT_LT(standard.size() * 5, all.size()) << "the default level should leave the radio's packets out";
  EXPECT_EQ(run_log(office, 90.0, EventSelection::all(), EventCompression::kGzip, "gzip"), all);
  EXPECT_EQ(run_log(office, 1.0, EventSelection::none(), EventCompression::kNone, "none"), "");
}

}  // namespace
}  // namespace smartobj::sim::output
