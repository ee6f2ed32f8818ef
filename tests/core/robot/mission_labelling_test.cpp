// The Mission on fake ports (mission_world.hpp) from a sighting to a label: the refined label, stalls on the way,
// the fallbacks to the scan sighting, the retry and the exclusion after failed searches, the fused label, and a
// boot at another clock reading.
#include <gtest/gtest.h>

#include <memory>
#include <vector>

#include "tests/core/robot/mission_world.hpp"

namespace smartobj::core::robot {
namespace {

using namespace mission_world;

// The whole mission on one object the camera can see: its cloud arrives, the scan sights it, the robot stands
// off, refines with still frames and labels the mote near the object's true place.
TEST(Mission, ARecognisedObjectIsLabelledNearWhereItIs) {
  MissionConfig config = basic_config();
  const Point2D object{4.5, 2.5};
  World w(config, {ScriptedMote{5, "poster", object, poster_blocks()}}, poster_scene(object, config.camera_mount));
  w.start_with_known_motes();
  w.run();
  ASSERT_TRUE(w.mission->done()) << w.heard->story();
  for (const char* type : {"discovery_mode", "descriptors", "scan", "sighted", "approach", "labelled"})
    EXPECT_EQ(w.heard->count(type), 1) << type << "\n" << w.heard->story();
  EXPECT_EQ(w.heard->count("gave_up"), 0);
  EXPECT_EQ(w.heard->first("complete")->detail, "1 objects labelled");
  const auto labels = w.mission->labels();
  ASSERT_EQ(labels.size(), 1U);
  EXPECT_EQ(labels[0].mote_id, 5);
  EXPECT_EQ(labels[0].name, "poster");
  EXPECT_TRUE(labels[0].refined);
  EXPECT_EQ(labels[0].detections, config.refine_frames);
  EXPECT_LT(std::hypot(labels[0].position.x - object.x, labels[0].position.y - object.y), 0.25);
  // Refined at the stand-off.
  const Pose2D at_label = *w.heard->pose_at_first("labelled");
  EXPECT_NEAR(distance(at_label, object), config.standoff_m, 0.25);
  // The camera streams only while scanning and refining: no frame before the scan or after the label.
  ASSERT_GT(w.camera->frames(), 0);
  EXPECT_GT(w.camera->frame_times().front(), w.heard->first("scan")->time);
  EXPECT_LE(w.camera->frame_times().back(), w.heard->first("labelled")->time);
  EXPECT_FALSE(w.camera->streaming());
  // In open space a perfect base never stalls, so it never backs off.
  EXPECT_EQ(w.base->reversing_steps(), 0) << "first reversal at " << (w.base->reversals().empty() ? -1.0 : w.base->reversals()[0].seconds()) << "\n" << w.heard->story();
}

// With a floor plan, a stall on a leg is learned as an obstacle and counted: past max_bumps_per_leg the leg
// ends as blocked and the next viewpoint is tried, well before the phase timeout.
TEST(Mission, StallsPastMaxBumpsPerLegEndTheLegAsBlocked) {
  MissionConfig config = basic_config();
  config.floor_plan = test::room_with_door();
  config.explore.slam.bounds = {0, 0, 6, 4};
  config.viewpoints = 2;
  config.max_bumps_per_leg = 2;
  World w(config, {silent(5, "mug", {2, 3})}, blank_scene());
  w.start_with_known_motes();
  ASSERT_TRUE(w.run_until("explored"));
  w.base->set_blocked([](const Pose2D&) { return true; });
  w.run();
  ASSERT_TRUE(w.mission->done()) << w.heard->story();
  const auto travels = w.heard->of("travel"), blocked = w.heard->of("travel_blocked");
  ASSERT_EQ(travels.size(), 2U) << w.heard->story();
  ASSERT_EQ(blocked.size(), 2U) << w.heard->story();
  for (std::size_t i = 0; i < 2; ++i) {
    EXPECT_EQ(blocked[i].detail, "3 bumps on the way");
    EXPECT_LT(blocked[i].time, travels[i].time + config.phase_timeout);
  }
  EXPECT_EQ(w.heard->count("bump"), 6);
  EXPECT_EQ(w.heard->count("travel_timeout"), 0);
  EXPECT_EQ(w.heard->first("gave_up")->detail, "could not reach a viewpoint");
}

// Without a floor plan there is nothing to learn a stall's obstacle into, but the stall still counts: a leg
// into an unmapped obstacle ends as blocked after max_bumps_per_leg stalls instead of pushing for the whole
// phase_timeout, which is what max_bumps_per_leg exists to prevent ("pushing on only adds drift").
TEST(Mission, WithoutAFloorPlanStallsStillCountAgainstMaxBumpsPerLeg) {
  MissionConfig config = basic_config();
  config.viewpoints = 1;
  config.max_bumps_per_leg = 2;
  World w(config, {silent(5, "mug", {5, 3})}, blank_scene());
  w.start_with_known_motes();
  ASSERT_TRUE(w.run_until("explored"));
  w.base->set_blocked([](const Pose2D&) { return true; });
  w.run();
  ASSERT_TRUE(w.mission->done()) << w.heard->story();
  const auto blocked = w.heard->first("travel_blocked");
  ASSERT_TRUE(blocked) << w.heard->story();
  EXPECT_EQ(blocked->detail, "3 bumps on the way");
  EXPECT_EQ(w.heard->count("travel_timeout"), 0);
}

// An approach that never arrives (the base stops for good after the sighting): at the phase timeout the
// target is labelled from its scan sighting alone, when unconfirmed sightings may be labels.
TEST(Mission, AnApproachThatNeverArrivesIsLabelledFromTheScanSightingWhenAllowed) {
  MissionConfig config = basic_config();
  config.phase_timeout = Time::s(8);
  config.label_unconfirmed = true;
  config.standoff_near_m = 0;
  const Point2D object{4.5, 2.5};
  World w(config, {ScriptedMote{5, "poster", object, poster_blocks()}}, poster_scene(object, config.camera_mount));
  w.start_with_known_motes();
  ASSERT_TRUE(w.run_until("approach")) << w.heard->story();
  w.base->set_blocked([](const Pose2D&) { return true; });
  w.run();
  ASSERT_TRUE(w.mission->done()) << w.heard->story();
  const auto approach = w.heard->first("approach"), timeout = w.heard->first("approach_timeout");
  ASSERT_TRUE(timeout) << w.heard->story();
  EXPECT_GT(timeout->time, approach->time + config.phase_timeout);
  EXPECT_LE(timeout->time, approach->time + config.phase_timeout + config.explore.control_period);
  const auto labelled = w.heard->first("labelled");
  ASSERT_TRUE(labelled);
  EXPECT_TRUE(contains(labelled->detail, "(scan sighting only)")) << labelled->detail;
  const auto labels = w.mission->labels();
  ASSERT_EQ(labels.size(), 1U);
  EXPECT_FALSE(labels[0].refined);
  EXPECT_EQ(labels[0].detections, 1);
  EXPECT_LT(std::hypot(labels[0].position.x - object.x, labels[0].position.y - object.y), 0.4);
}

// By default a stuck approach does not label at once (and is not tried again from nearer): only when the target
// has no viewpoint left is the label its scan sighting.
TEST(Mission, AnApproachThatNeverArrivesIsLabelledFromTheScanSightingOnceNoViewpointIsLeft) {
  MissionConfig config = basic_config();
  config.phase_timeout = Time::s(8);
  config.viewpoints = 1;
  const Point2D object{4.5, 2.5};
  World w(config, {ScriptedMote{5, "poster", object, poster_blocks()}}, poster_scene(object, config.camera_mount));
  w.start_with_known_motes();
  ASSERT_TRUE(w.run_until("approach")) << w.heard->story();
  w.base->set_blocked([](const Pose2D&) { return true; });
  w.run();
  ASSERT_TRUE(w.mission->done()) << w.heard->story();
  EXPECT_EQ(w.heard->count("approach_timeout"), 1) << w.heard->story();
  EXPECT_EQ(w.heard->count("closer_look"), 0) << w.heard->story();
  const auto unconfirmed = w.heard->first("unconfirmed"), labelled = w.heard->first("labelled");
  ASSERT_TRUE(unconfirmed && labelled) << w.heard->story();
  EXPECT_LE(unconfirmed->time, labelled->time);
  EXPECT_TRUE(contains(labelled->detail, "(scan sighting only)")) << labelled->detail;
  EXPECT_EQ(w.heard->count("gave_up"), 0);
  ASSERT_EQ(w.mission->labels().size(), 1U);
  EXPECT_FALSE(w.mission->labels()[0].refined);
}

// The object seen in the scan, then gone for good: after refine_attempts frames without it the robot looks once
// more from nearer, and after as many frames again the sighting is unconfirmed. With label_unconfirmed the label
// is that sighting at once; by default the other viewpoints are tried first, and as none sees it, the label is
// the sighting when they are used up. The place is not excluded: the object was seen there.
TEST(Mission, AnObjectLostAtTheStandOffIsLookedAtFromNearerThenLabelledFromItsSighting) {
  for (const bool label_unconfirmed : {false, true}) {
    SCOPED_TRACE(label_unconfirmed ? "label_unconfirmed" : "default");
    MissionConfig config = basic_config();
    config.label_unconfirmed = label_unconfirmed;
    config.not_seen_radius_m = 1.0;
    const Point2D object{4.5, 2.5};
    auto shown = std::make_shared<bool>(true);
    FakeCamera::Scene scene = [shown, seen = poster_scene(object, config.camera_mount)](const Pose2D& p) {
      return *shown ? seen(p) : cv::Mat(480, 640, CV_8UC3, cv::Scalar(128, 128, 128));
    };
    World w(config, {ScriptedMote{5, "poster", object, poster_blocks()}}, scene);
    w.start_with_known_motes();
    ASSERT_TRUE(w.run_until("sighted")) << w.heard->story();
    *shown = false;
    const std::size_t before = w.heard->recognitions.size();
    ASSERT_TRUE(w.run_until("unconfirmed")) << w.heard->story();
    EXPECT_EQ(w.heard->recognitions.size() - before, 2 * static_cast<std::size_t>(config.refine_attempts));
    ASSERT_TRUE(w.heard->first("closer_look")) << w.heard->story();
    ASSERT_EQ(w.heard->of("approach").size(), 2U) << w.heard->story();
    // Nearer than the stand-off, not nearer than standoff_near_m (the poster's framing may stop it sooner).
    const double first_look = distance(*w.heard->pose_at_first("closer_look"), object);
    const double last_look = distance(*w.heard->pose_at_first("unconfirmed"), object);
    EXPECT_NEAR(first_look, config.standoff_m, 0.25);
    EXPECT_LT(last_look, first_look - config.standoff_near_step_m) << w.heard->story();
    EXPECT_GT(last_look, config.standoff_near_m - 0.1) << w.heard->story();
    w.run();
    ASSERT_TRUE(w.mission->done()) << w.heard->story();
    const auto labelled = w.heard->first("labelled");
    ASSERT_TRUE(labelled) << w.heard->story();
    EXPECT_TRUE(contains(labelled->detail, "(scan sighting only)"));
    ASSERT_EQ(w.mission->labels().size(), 1U);
    EXPECT_FALSE(w.mission->labels()[0].refined);
    EXPECT_LT(std::hypot(w.mission->labels()[0].position.x - object.x, w.mission->labels()[0].position.y - object.y), 0.4);
    EXPECT_EQ(w.heard->count("excluded"), 0) << w.heard->story();
    if (label_unconfirmed) {
      EXPECT_EQ(w.heard->count("travel"), 1) << w.heard->story();
    } else {
      EXPECT_EQ(w.heard->count("travel"), config.viewpoints) << "every viewpoint is tried\n" << w.heard->story();
      EXPECT_EQ(w.heard->count("not_seen"), config.viewpoints - 1) << w.heard->story();
    }
  }
}

// An object that only the sweep frames recognise (here: hidden whenever the camera faces it, as the still
// frames do) is labelled when a sweep from a second viewpoint sights it where the first did.
TEST(Mission, TwoAgreeingSweepSightingsFromTwoViewpointsMakeALabel) {
  MissionConfig config = basic_config();
  const Point2D object{4.5, 2.5};
  const CameraMount2D mount = config.camera_mount;
  FakeCamera::Scene scene = [object, mount, seen = poster_scene(object, mount)](const Pose2D& p) {
    const Pose2D cam = camera_pose(p, mount);
    const double bearing = common::wrap_angle(std::atan2(object.y - cam.y, object.x - cam.x) - cam.theta);
    return std::abs(bearing) > 0.15 ? seen(p) : cv::Mat(480, 640, CV_8UC3, cv::Scalar(128, 128, 128));
  };
  World w(config, {ScriptedMote{5, "poster", object, poster_blocks()}}, scene);
  w.start_with_known_motes();
  w.run();
  ASSERT_TRUE(w.mission->done()) << w.heard->story();
  EXPECT_EQ(w.heard->count("unconfirmed"), 1) << w.heard->story();
  EXPECT_EQ(w.heard->count("sighted"), 2) << w.heard->story();
  const auto labels = w.mission->labels();
  ASSERT_EQ(labels.size(), 1U) << w.heard->story();
  EXPECT_FALSE(labels[0].refined);
  EXPECT_LT(std::hypot(labels[0].position.x - object.x, labels[0].position.y - object.y), config.sighting_agreement_m);
  EXPECT_EQ(w.heard->count("travel"), 2) << "labelled at the second viewpoint\n" << w.heard->story();
}

// A target none of whose viewpoints could be reached is tried once more when nothing else is left, if retries
// are on: that failure was the way there, not the search.
TEST(Mission, AnUnreachedTargetIsTriedOnceMoreAtTheEnd) {
  MissionConfig config = basic_config();
  config.viewpoints = 1;
  config.phase_timeout = Time::s(10);
  config.retry_moved_m = 0.5;
  config.explore.discovery.transfer_idle_timeout = Time::ms(200);
  config.explore.discovery.max_request_rounds = 1;
  World w(config, {silent(5, "mug", {5, 3})}, blank_scene());
  w.start_with_known_motes();
  ASSERT_TRUE(w.run_until("explored"));
  w.base->set_blocked([](const Pose2D&) { return true; });
  ASSERT_TRUE(w.run_until("gave_up")) << w.heard->story();
  EXPECT_EQ(w.heard->first("gave_up")->detail, "could not reach a viewpoint");
  w.base->set_blocked(nullptr);
  w.run();
  ASSERT_TRUE(w.mission->done()) << w.heard->story();
  const auto retry = w.heard->first("retry");
  ASSERT_TRUE(retry) << w.heard->story();
  EXPECT_EQ(retry->mote_id, 5);
  EXPECT_TRUE(contains(retry->detail, "no viewpoint was reached before")) << retry->detail;
  EXPECT_EQ(w.heard->count("target_chosen"), 2);
  EXPECT_EQ(w.heard->count("discovery_mode"), 1) << "the retry got there\n" << w.heard->story();
  const auto gave_up = w.heard->of("gave_up");
  ASSERT_EQ(gave_up.size(), 2U);
  EXPECT_EQ(gave_up[1].detail, "mote silent: no descriptor arrived");
}

// Failed sweeps from two viewpoints tell SLAM where the mote is not (not_seen_radius_m): around the estimate
// the viewpoints were chosen around, once, when the target is given up.
TEST(Mission, FailedSweepsFromTwoViewpointsExcludeTheSearchedPlace) {
  MissionConfig config = basic_config();
  config.viewpoints = 2;
  config.scan_half_width_rad = 0.6;
  config.not_seen_radius_m = 1.0;
  const Point2D mug{4, 3};
  FakeCamera::Config camera;
  camera.intrinsics = intrinsics(160, 120);
  World w(config, {ScriptedMote{5, "mug", mug, poster_blocks(20)}}, blank_scene(), camera);
  w.start_with_known_motes();
  w.run();
  ASSERT_TRUE(w.mission->done()) << w.heard->story();
  EXPECT_EQ(w.heard->count("not_seen"), 2);
  ASSERT_EQ(w.heard->count("excluded"), 1) << w.heard->story();
  ASSERT_EQ(w.heard->exclusions.size(), 1U);
  const auto& e = w.heard->exclusions[0];
  EXPECT_EQ(e.mote_id, 5);
  EXPECT_DOUBLE_EQ(e.radius_m, 1.0);
  EXPECT_LT(std::hypot(e.x_m - mug.x, e.y_m - mug.y), 0.2);
  EXPECT_EQ(e.time, w.heard->first("gave_up")->time);
}

// The poster's mission steered by SLAM with its camera fixes fused, run to its end.
std::unique_ptr<World> fused_poster_mission(MissionConfig config, Point2D object) {
  config.localisation = Localisation::kSlam;
  config.fuse_camera = true;
  auto w = std::make_unique<World>(config, std::vector<ScriptedMote>{ScriptedMote{5, "poster", object, poster_blocks()}},
                                   poster_scene(object, config.camera_mount));
  w->start_with_known_motes();
  w->run();
  return w;
}

// With SLAM localisation and camera fusion the refined fix goes into the map, and the label is the mote's map
// estimate, now and as the map moves on.
TEST(Mission, AFusedLabelIsTheMotesMapEstimateWithLabelFromMap) {
  MissionConfig config = basic_config();
  config.label_from_map = true;
  const Point2D object{4.5, 2.5};
  const auto w = fused_poster_mission(config, object);
  ASSERT_TRUE(w->mission->done()) << w->heard->story();
  ASSERT_FALSE(w->heard->camera_fixes.empty());
  const auto& fix = w->heard->camera_fixes.back();
  EXPECT_EQ(fix.mote_id, 5);
  EXPECT_EQ(fix.time, w->heard->first("labelled")->time);
  EXPECT_NEAR(fix.range_m, config.standoff_m, 0.3);
  const auto labels = w->mission->labels();
  ASSERT_EQ(labels.size(), 1U);
  EXPECT_TRUE(labels[0].in_map);
  const auto map = w->mission->explorer().slam().mote(5);
  ASSERT_TRUE(map);
  EXPECT_DOUBLE_EQ(labels[0].position.x, map->mean.x());
  EXPECT_DOUBLE_EQ(labels[0].position.y, map->mean.y());
  EXPECT_LT(std::hypot(labels[0].position.x - object.x, labels[0].position.y - object.y), 0.25);
}

// By default the fix still goes into the map, but the label is where the camera placed the object: the
// detections' mean, not the mote's map estimate.
TEST(Mission, AFusedLabelIsTheCamerasFixByDefault) {
  const Point2D object{4.5, 2.5};
  const auto w = fused_poster_mission(basic_config(), object);
  ASSERT_TRUE(w->mission->done()) << w->heard->story();
  ASSERT_FALSE(w->heard->camera_fixes.empty()) << "the fix was not fused";
  const auto labels = w->mission->labels();
  ASSERT_EQ(labels.size(), 1U);
  EXPECT_FALSE(labels[0].in_map);
  const auto map = w->mission->explorer().slam().mote(5);
  ASSERT_TRUE(map);
  EXPECT_NE(labels[0].position.x, map->mean.x());
  EXPECT_LT(std::hypot(labels[0].position.x - object.x, labels[0].position.y - object.y), 0.25);
}

// The core has no clock of its own but the Timer port's: a mission booted at another time of the host's clock
// does the same things, at the same offsets from its start.
TEST(Mission, DoesTheSameWhateverTheClockReadsAtBoot) {
  const MissionConfig config = basic_config();
  const Point2D object{4.5, 2.5};
  const auto story = [&](Time origin) {
    World w(config, {ScriptedMote{5, "poster", object, poster_blocks()}, silent(6, "kettle", {2, 4})},
            poster_scene(object, config.camera_mount), {}, origin);
    w.start_with_known_motes();
    w.run();
    EXPECT_TRUE(w.mission->done()) << w.heard->story();
    std::vector<std::string> out;
    for (const auto& e : w.heard->events)
      out.push_back(std::to_string((e.time - origin).count_ns()) + " " + core::robot::to_string(e.type) + " " + std::to_string(e.mote_id) + " " +
                    e.detail);
    return out;
  };
  const auto at_zero = story(Time::zero());
  EXPECT_EQ(story(Time::s(86'400)), at_zero);
  EXPECT_GE(at_zero.size(), 10U);
}

}  // namespace
}  // namespace smartobj::core::robot
