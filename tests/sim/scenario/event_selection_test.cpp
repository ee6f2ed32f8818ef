// run.outputs.events: levels, categories and lists name a set of categories; the text form parses back to the
// same set; anything else is refused with the valid names; the scenario key takes a scalar or a list.
#include "sim/scenario/event_selection.hpp"

#include <gtest/gtest.h>

#include "sim/scenario/load_scenario.hpp"
#include "sim/scenario/write_scenario.hpp"

namespace smartobj::sim::scenario {
namespace {

using C = EventCategory;

EventSelection parsed(std::string_view text) {
  EventSelection s = EventSelection::none();
  const auto error = EventSelection::parse(text, s);
  EXPECT_FALSE(error) << text << ": " << error.value_or("");
  return s;
}

TEST(EventSelection, LevelsNameTheirCategories) {
  EXPECT_TRUE(parsed("none").empty());
  EXPECT_EQ(parsed("all"), EventSelection::all());
  const EventSelection standard = parsed("default");
  for (const auto& [c, name] : core::config::EnumNames<EventCategory>::values)
    EXPECT_EQ(standard.has(c), c != C::kRadio && c != C::kSlam) << name;
  EXPECT_EQ(parsed("true"), standard);
  EXPECT_EQ(parsed("false"), EventSelection::none());
}

TEST(EventSelection, AListIsTheUnionOfItsNames) {
  const EventSelection s = parsed("mission, slam");
  EXPECT_TRUE(s.has(C::kMission));
  EXPECT_TRUE(s.has(C::kSlam));
  EXPECT_FALSE(s.has(C::kRun));
  EXPECT_FALSE(s.has(C::kRadio));
  EXPECT_EQ(parsed("default,radio, slam"), EventSelection::all());
  EXPECT_EQ(parsed("radio"), EventSelection::none().with(C::kRadio));
}

TEST(EventSelection, TextParsesBackToTheSameSelection) {
  for (const EventSelection s : {EventSelection::none(), EventSelection::standard(), EventSelection::all(),
                                 EventSelection::none().with(C::kMission).with(C::kRobot),
                                 EventSelection::all().without(C::kMission)})
    EXPECT_EQ(parsed(s.text()), s) << s.text();
  EXPECT_EQ(EventSelection::none().with(C::kMission).with(C::kRobot).text(), "robot, mission");
}

TEST(EventSelection, AnUnknownNameIsRefusedWithTheValidOnes) {
  EventSelection s = EventSelection::all();
  const auto error = EventSelection::parse("mission, radios", s);
  ASSERT_TRUE(error);
  EXPECT_NE(error->find("got 'radios' (did you mean 'radio'?)"), std::string::npos) << *error;
  for (const char* name : {"'none'", "'default'", "'all'", "'run'", "'robot'", "'discovery'", "'slam'", "'mission'"})
    EXPECT_NE(error->find(name), std::string::npos) << name;
  EXPECT_EQ(s, EventSelection::all()) << "a failed parse leaves the value untouched";
  EXPECT_TRUE(EventSelection::parse("", s));
  EXPECT_TRUE(EventSelection::parse("mission,", s));
}

Scenario with_outputs(const std::string& outputs) {
  return load_scenario_from_string(
      "world: {bounds: {min: [0, 0], max: [10, 8]}}\nrobot: {start: {x: 1, y: 1}}\nrun: {outputs: " + outputs + "}\n",
      "outputs.yaml");
}

TEST(EventSelection, TheScenarioKeyTakesALevelOrAListAndTheResolvedScenarioKeepsIt) {
  EXPECT_EQ(with_outputs("{}").run.outputs.events, EventSelection::standard());
  EXPECT_EQ(with_outputs("{events: all}").run.outputs.events, EventSelection::all());
  EXPECT_EQ(with_outputs("{events: false}").run.outputs.events, EventSelection::none());
  const Scenario listed = with_outputs("{events: [mission, slam], events_compression: gzip}");
  EXPECT_EQ(listed.run.outputs.events, EventSelection::none().with(C::kMission).with(C::kSlam));
  EXPECT_EQ(listed.run.outputs.events_compression, EventCompression::kGzip);
  const Scenario again = load_scenario_from_string(write_scenario_yaml(listed, {"test", 1}), "resolved.yaml");
  EXPECT_EQ(again.run.outputs.events, listed.run.outputs.events);
  EXPECT_EQ(again.run.outputs.events_compression, EventCompression::kGzip);
  EXPECT_THROW(with_outputs("{events_compression: zip}"), ScenarioError);
}

}  // namespace
}  // namespace smartobj::sim::scenario
