#pragma once
// Which mote the mission visits next. The nearest one not yet done; once every mote is done, a mote whose
// camera search failed gets one more search if its radio estimate has since moved retry_moved_m from where
// the failed search looked. Why: a particle filter that converged on the wrong place keeps hearing its mote
// while the robot visits the others, and in the office the estimate the robot first went to was 4-6 m off in 3
// of 20 seeds (bench/mission/README.md); searching the same place again would find nothing new.
// A mote the robot could not even reach a viewpoint of (stalls in a door, no path) gets one more try at the
// end whatever its estimate does: that failure was the way there, not the search, and the way from wherever
// the robot ends up is another one, planned without the obstacles learned on the first (they are forgotten with
// the target). In the office a seed that stalled 10 times in one door reached its laptop so, by another door.
// A mote whose descriptors could not be had (silent, too few blocks, the transfer timed out) gets one more try at
// the end if it has been heard again since: a mote that lost power and rebooted, or was drowned by a burst of
// interference, answers again; one that stays silent is not visited twice for nothing.
#include <cstdint>
#include <map>
#include <optional>
#include <set>
#include <vector>

#include "core/common/pose2d.hpp"
#include "core/common/time.hpp"

namespace smartobj::core::robot {

struct Candidate {
  std::uint16_t id = 0;
  common::Point2D estimate;  // the mote's radio estimate now
  common::Time last_heard;   // the mote's last valid packet
};

struct Choice {
  std::uint16_t id = 0;
  common::Point2D estimate;
  std::optional<common::Point2D> searched_before;  // set for a retry of a failed search: where it looked
  bool retry = false;                              // the mote's second and last visit
  std::optional<common::Time> transfer_failed_at;  // set for a retry of a failed transfer: when it failed
};

class TargetQueue {
 public:
  explicit TargetQueue(double retry_moved_m = 0.0) : retry_moved_m_(retry_moved_m) {}

  // The nearest candidate to `robot` that is not done; else, the nearest retry. A retry is final: whatever it
  // gives, the mote is done. nullopt: nothing left to visit.
  std::optional<Choice> next(common::Point2D robot, const std::vector<Candidate>& candidates);
  // Labelled, or given up for a reason a new estimate cannot change (a silent mote, no descriptors).
  void done(std::uint16_t id) { done_.insert(id); }
  // The camera search around `searched_at` found nothing: a retry candidate, unless this was its retry.
  void search_failed(std::uint16_t id, common::Point2D searched_at);
  // No viewpoint of it was reached, so nothing was searched: a retry candidate (if retries are on, i.e.
  // retry_moved_m > 0) whatever its estimate does, unless this was its retry.
  void unreached(std::uint16_t id);
  // Its descriptor transfer failed at `at`: a retry candidate (if retries are on) once the mote is heard after
  // `at`, unless this was its retry.
  void transfer_failed(std::uint16_t id, common::Time at);

 private:
  double retry_moved_m_;
  std::set<std::uint16_t> done_;
  std::map<std::uint16_t, common::Point2D> failed_;  // first failed search: where it looked
  std::set<std::uint16_t> unreached_;                // first visit got to no viewpoint
  std::map<std::uint16_t, common::Time> silent_;     // first transfer failed: when
};

}  // namespace smartobj::core::robot
