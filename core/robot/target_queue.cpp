#include "core/robot/target_queue.hpp"

namespace smartobj::core::robot {

std::optional<Choice> TargetQueue::next(common::Point2D robot, const std::vector<Candidate>& candidates) {
  std::optional<Choice> best;
  auto consider = [&](const Candidate& c, std::optional<common::Point2D> before, bool retry,
                      std::optional<common::Time> silent = std::nullopt) {
    if (!best || common::distance(c.estimate, robot) < common::distance(best->estimate, robot))
      best = Choice{c.id, c.estimate, before, retry, silent};
  };
  for (const auto& c : candidates)
    if (!done_.count(c.id) && !failed_.count(c.id) && !unreached_.count(c.id) && !silent_.count(c.id))
      consider(c, std::nullopt, false);
  if (!best && retry_moved_m_ > 0.0) {
    for (const auto& c : candidates) {
      const auto f = failed_.find(c.id);
      if (f != failed_.end() && common::distance(c.estimate, f->second) >= retry_moved_m_)
        consider(c, f->second, true);
      else if (unreached_.count(c.id))
        consider(c, std::nullopt, true);
      else if (const auto q = silent_.find(c.id); q != silent_.end() && c.last_heard > q->second)
        consider(c, std::nullopt, true, q->second);
    }
  }
  if (best && best->retry) {
    failed_.erase(best->id);
    unreached_.erase(best->id);
    silent_.erase(best->id);
    done_.insert(best->id);
  }
  return best;
}

void TargetQueue::search_failed(std::uint16_t id, common::Point2D searched_at) {
  if (done_.count(id)) return;  // its retry
  failed_[id] = searched_at;
}

void TargetQueue::unreached(std::uint16_t id) {
  if (done_.count(id)) return;  // its retry
  unreached_.insert(id);
}

void TargetQueue::transfer_failed(std::uint16_t id, common::Time at) {
  if (done_.count(id)) return;  // its retry
  silent_[id] = at;
}

}  // namespace smartobj::core::robot
