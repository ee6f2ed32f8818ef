#include "core/slam/information_window.hpp"

#include <gtest/gtest.h>

#include <vector>

namespace smartobj::core::slam {
namespace {

TEST(InformationWindow, ForgetsByWorthNotByCount) {
  InformationWindow<int> w(3.0);
  w.push(1, 1.0);
  w.push(2, 1.0);
  w.push(3, 1.0);
  EXPECT_EQ(w.size(), 3u);
  w.push(4, 0.5);  // 3.5 held; without the oldest still 2.5 < 3: it stays
  EXPECT_EQ(w.size(), 4u);
  w.push(5, 1.0);  // 4.5; without 1 it is 3.5 >= 3, without 2 it would be 2.5: one goes
  EXPECT_EQ(std::vector<int>(w.begin(), w.end()), (std::vector<int>{2, 3, 4, 5}));
  EXPECT_DOUBLE_EQ(w.worth(), 3.5);
  w.push(6, 10.0);  // one strong packet outweighs them all; the newest always stays
  EXPECT_EQ(std::vector<int>(w.begin(), w.end()), (std::vector<int>{6}));
  w.clear();
  EXPECT_TRUE(w.empty());
  EXPECT_EQ(w.worth(), 0.0);
}

}  // namespace
}  // namespace smartobj::core::slam
