#include "fleet/core/thread_pool.hpp"

#include <gtest/gtest.h>

#include <atomic>
#include <chrono>
#include <set>
#include <stdexcept>
#include <string>
#include <thread>
#include <vector>

namespace fleet {
namespace {

TEST(ThreadPool, RunsEveryIndexExactlyOnce) {
  std::vector<std::atomic<int>> calls(1000);
  runInParallel(calls.size(), 4, [&](std::size_t i) { ++calls[i]; });
  for (std::size_t i = 0; i < calls.size(); ++i) EXPECT_EQ(calls[i].load(), 1) << "index " << i;
}

TEST(ThreadPool, ResultsWrittenByIndexDoNotDependOnTheThreadCount) {
  const auto squares = [](unsigned threads) {
    std::vector<std::size_t> out(257);
    runInParallel(out.size(), threads, [&](std::size_t i) { out[i] = i * i; });
    return out;
  };
  EXPECT_EQ(squares(1), squares(3));
  EXPECT_EQ(squares(1), squares(16));
  EXPECT_EQ(squares(1)[256], 256u * 256u);
}

TEST(ThreadPool, OneThreadRunsInIndexOrderOnTheCallingThread) {
  std::vector<std::size_t> order;
  std::set<std::thread::id> ids;
  for (unsigned threads : {0u, 1u}) {
    order.clear();
    runInParallel(5, threads, [&](std::size_t i) {
      order.push_back(i);
      ids.insert(std::this_thread::get_id());
    });
    EXPECT_EQ(order, (std::vector<std::size_t>{0, 1, 2, 3, 4}));
  }
  EXPECT_EQ(ids, std::set<std::thread::id>{std::this_thread::get_id()});
}

TEST(ThreadPool, NoTasksNoCalls) {
  int calls = 0;
  runInParallel(0, 4, [&](std::size_t) { ++calls; });
  EXPECT_EQ(calls, 0);
}

TEST(ThreadPool, TasksRunConcurrently) {
  // task 0 waits until another task has started beside it (for at most 10 s)
  std::atomic<int> started{0};
  std::atomic<bool> sawAnother{false};
  runInParallel(4, 4, [&](std::size_t i) {
    ++started;
    if (i != 0) return;
    const auto deadline = std::chrono::steady_clock::now() + std::chrono::seconds(10);
    while (started < 2 && std::chrono::steady_clock::now() < deadline) std::this_thread::yield();
    sawAnother = started >= 2;
  });
  EXPECT_TRUE(sawAnother);
}

TEST(ThreadPool, TheLowestIndexThatThrowsIsRethrown) {
  // index 7 throws at once, index 3 only after 7 has thrown: 3 is still rethrown
  std::atomic<bool> sevenThrew{false};
  for (int attempt = 0; attempt < 3; ++attempt) {
    sevenThrew = false;
    try {
      runInParallel(10, 4, [&](std::size_t i) {
        if (i == 7) {
          sevenThrew = true;
          throw std::runtime_error("7");
        }
        if (i == 3) {
          const auto deadline = std::chrono::steady_clock::now() + std::chrono::seconds(10);
          while (!sevenThrew && std::chrono::steady_clock::now() < deadline)
            std::this_thread::yield();
          throw std::runtime_error("3");
        }
      });
      ADD_FAILURE() << "nothing was rethrown";
    } catch (const std::runtime_error& e) {
      EXPECT_STREQ(e.what(), "3");
    }
  }
}

TEST(ThreadPool, AnExceptionStopsTheOthersTakingNewWork) {
  std::atomic<int> calls{0};
  EXPECT_THROW(runInParallel(100000, 2,
                             [&](std::size_t i) {
                               ++calls;
                               if (i == 0) throw std::invalid_argument("bad");
                               std::this_thread::sleep_for(std::chrono::microseconds(50));
                             }),
               std::invalid_argument);
  EXPECT_LT(calls.load(), 100000);
}

TEST(ThreadPool, OneThreadStopsAtTheFirstException) {
  std::vector<std::size_t> ran;
  EXPECT_THROW(runInParallel(5, 1,
                             [&](std::size_t i) {
                               ran.push_back(i);
                               if (i == 2) throw std::runtime_error("2");
                             }),
               std::runtime_error);
  EXPECT_EQ(ran, (std::vector<std::size_t>{0, 1, 2}));
}

}  // namespace
}  // namespace fleet
