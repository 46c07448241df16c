// Prefetch: items made on threads of their own come back in list order, no more than `ahead`
// are made before the caller takes them, and a job's exception comes out in that item's turn.
#include <gtest/gtest.h>

#include <atomic>
#include <chrono>
#include <stdexcept>
#include <thread>

#include "hernav/core/prefetch.hpp"

namespace hernav {
namespace {

TEST(Prefetch, HandsBackItemsInOrderAndRunsAtMostAheadOfTheCaller) {
  std::atomic<int> started{0};
  // Later items finish first: order must come from the list, not from who finishes.
  Prefetch<int> items(6, 2, [&](std::size_t i) {
    ++started;
    std::this_thread::sleep_for(std::chrono::milliseconds(5 * (6 - static_cast<int>(i))));
    return static_cast<int>(i) * 10;
  });
  std::this_thread::sleep_for(std::chrono::milliseconds(100));
  EXPECT_LE(started.load(), 2);  // two ahead at most, none taken yet
  for (int i = 0; i < 6; ++i) {
    EXPECT_EQ(items.next(), i * 10);
    EXPECT_LE(started.load(), std::min(6, i + 3));  // the taken ones and two more
  }
  EXPECT_EQ(started.load(), 6);
}

TEST(Prefetch, AJobsErrorComesOutInItsTurn) {
  Prefetch<int> items(3, 2, [](std::size_t i) {
    if (i == 1) throw std::runtime_error("room 1 is broken");
    return static_cast<int>(i);
  });
  EXPECT_EQ(items.next(), 0);
  try {
    items.next();
    FAIL() << "item 1's error did not come out";
  } catch (const std::runtime_error& e) {
    EXPECT_STREQ(e.what(), "room 1 is broken");
  }
  EXPECT_EQ(items.next(), 2);
}

TEST(Prefetch, AnEmptyListStartsNothing) {
  int calls = 0;
  { Prefetch<int> none(0, 2, [&](std::size_t) { return ++calls; }); }
  EXPECT_EQ(calls, 0);
}

}  // namespace
}  // namespace hernav
