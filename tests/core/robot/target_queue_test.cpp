// The mission visits the nearest mote first, and searches a failed one again only when every other is done
// and its estimate has moved, or none of its viewpoints was reached; once.
#include "core/robot/target_queue.hpp"

#include <gtest/gtest.h>

namespace smartobj::core::robot {
namespace {

TEST(TargetQueue, NearestFirstAndDoneMotesAreNotVisitedAgain) {
  TargetQueue q;
  const std::vector<Candidate> c = {{1, {5, 0}, {}}, {2, {1, 0}, {}}, {3, {3, 0}, {}}};
  auto n = q.next({0, 0}, c);
  ASSERT_TRUE(n);
  EXPECT_EQ(n->id, 2);
  EXPECT_FALSE(n->searched_before);
  q.done(2);
  EXPECT_EQ(q.next({0, 0}, c)->id, 3);
  q.done(3);
  q.done(1);
  EXPECT_FALSE(q.next({0, 0}, c));
}

TEST(TargetQueue, AFailedSearchIsRetriedLastOnceAndOnlyIfTheEstimateMoved) {
  TargetQueue q(1.0);
  q.search_failed(2, {1, 0});
  // Mote 1 still to do: it comes first even though mote 2 is nearer.
  std::vector<Candidate> c = {{1, {5, 0}, {}}, {2, {1, 3}, {}}};
  EXPECT_EQ(q.next({0, 0}, c)->id, 1);
  q.done(1);
  // Moved 0.5 m: the same place, no retry.
  c[1].estimate = {1, 0.5};
  EXPECT_FALSE(q.next({0, 0}, c));
  // Moved 3 m: searched once more, and told where the failed search looked.
  c[1].estimate = {1, 3};
  const auto n = q.next({0, 0}, c);
  ASSERT_TRUE(n);
  EXPECT_EQ(n->id, 2);
  ASSERT_TRUE(n->searched_before);
  EXPECT_DOUBLE_EQ(n->searched_before->x, 1.0);
  EXPECT_DOUBLE_EQ(n->searched_before->y, 0.0);
  // The retry fails too: final, whatever the estimate does next.
  q.search_failed(2, {1, 3});
  c[1].estimate = {4, 4};
  EXPECT_FALSE(q.next({0, 0}, c));
}

TEST(TargetQueue, AnUnreachedMoteIsRetriedLastOnceWhereverItsEstimateIs) {
  TargetQueue q(1.0);
  q.unreached(2);
  std::vector<Candidate> c = {{1, {5, 0}, {}}, {2, {1, 0}, {}}};
  const auto first = q.next({0, 0}, c);
  ASSERT_TRUE(first);
  EXPECT_EQ(first->id, 1);
  q.done(1);
  // Its estimate has not moved: retried all the same, as a retry with no failed search to report.
  const auto n = q.next({0, 0}, c);
  ASSERT_TRUE(n);
  EXPECT_EQ(n->id, 2);
  EXPECT_TRUE(n->retry);
  EXPECT_FALSE(n->searched_before);
  // Unreached again: final.
  q.unreached(2);
  EXPECT_FALSE(q.next({0, 0}, c));
  // A failed search's retry is marked as one too; a first visit is not.
  TargetQueue r(1.0);
  const auto visit = r.next({0, 0}, c);
  ASSERT_TRUE(visit);
  EXPECT_FALSE(visit->retry);
  r.search_failed(2, {1, 0});
  r.done(1);
  c[1].estimate = {1, 2};
  const auto again = r.next({0, 0}, c);
  ASSERT_TRUE(again);
  EXPECT_TRUE(again->retry);
}

TEST(TargetQueue, WithoutRetriesAnUnreachedMoteIsFinal) {
  TargetQueue q;
  q.unreached(2);
  EXPECT_FALSE(q.next({0, 0}, {{2, {1, 0}, {}}}));
}

TEST(TargetQueue, WithoutARetryDistanceAFailedSearchIsFinal) {
  TargetQueue q;
  q.search_failed(2, {1, 0});
  EXPECT_FALSE(q.next({0, 0}, {{2, {4, 4}, {}}}));
}

TEST(TargetQueue, AMoteWhoseTransferFailedIsRetriedLastOnceOnlyAfterItIsHeardAgain) {
  using common::Time;
  TargetQueue q(1.0);
  q.transfer_failed(2, Time::s(50));
  std::vector<Candidate> c = {{1, {5, 0}, Time::s(40)}, {2, {1, 0}, Time::s(49)}};
  // Mote 1 still to do comes first, though mote 2 is nearer.
  EXPECT_EQ(q.next({0, 0}, c)->id, 1);
  q.done(1);
  // Silent since its transfer failed: not visited again for nothing.
  EXPECT_FALSE(q.next({0, 0}, c));
  // Heard again (rebooted, or the interference is over): one more visit, and only one.
  c[1].last_heard = Time::s(80);
  const auto n = q.next({0, 0}, c);
  ASSERT_TRUE(n);
  EXPECT_EQ(n->id, 2);
  EXPECT_TRUE(n->retry);
  ASSERT_TRUE(n->transfer_failed_at);
  EXPECT_EQ(*n->transfer_failed_at, Time::s(50));
  q.transfer_failed(2, Time::s(90));
  c[1].last_heard = Time::s(120);
  EXPECT_FALSE(q.next({0, 0}, c));
}

TEST(TargetQueue, WithoutRetriesAFailedTransferIsNotTriedAgain) {
  using common::Time;
  TargetQueue q;  // retry_moved_m = 0: retries off
  q.transfer_failed(2, Time::s(50));
  EXPECT_FALSE(q.next({0, 0}, {{2, {1, 0}, Time::s(80)}}));
}

}  // namespace
}  // namespace smartobj::core::robot
