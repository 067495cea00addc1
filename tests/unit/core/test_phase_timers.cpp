// Phase timers accumulate per phase, keep first-use order, and summarise.
#include <chrono>
#include <stdexcept>
#include <thread>

#include <gtest/gtest.h>

#include "core/phase_timers.hpp"

namespace frazil {
namespace {

TEST(PhaseTimers, AddAccumulatesSecondsAndCalls) {
  PhaseTimers timers;
  timers.add("fluid", 0.25);
  timers.add("contacts", 1.0);
  timers.add("fluid", 0.5);
  ASSERT_EQ(timers.phases().size(), 2u);
  EXPECT_EQ(timers.phases()[0].name, "fluid");  // first-use order
  EXPECT_DOUBLE_EQ(timers.phases()[0].seconds, 0.75);
  EXPECT_EQ(timers.phases()[0].calls, 2);
  EXPECT_DOUBLE_EQ(timers.seconds("contacts"), 1.0);
  EXPECT_DOUBLE_EQ(timers.seconds("never"), 0.0);
}

// Another timer's phase comes with its seconds and its calls, to a new phase or an existing one.
TEST(PhaseTimers, AddingAPhaseKeepsItsSecondsAndCalls) {
  PhaseTimers t;
  t.add("fluid solve", 0.5);
  t.add(PhaseTime{"fluid solve", 2.0, 40});
  t.add(PhaseTime{"particles", 1.25, 7});
  ASSERT_EQ(t.phases().size(), 2u);
  EXPECT_DOUBLE_EQ(t.phases()[0].seconds, 2.5);
  EXPECT_EQ(t.phases()[0].calls, 41);
  EXPECT_EQ(t.phases()[1].name, "particles");
  EXPECT_DOUBLE_EQ(t.phases()[1].seconds, 1.25);
  EXPECT_EQ(t.phases()[1].calls, 7);
}

TEST(PhaseTimers, ScopesMeasureAtLeastTheirDuration) {
  PhaseTimers timers;
  for (int i = 0; i < 3; ++i) {
    auto scope = timers.scope("sleep");
    std::this_thread::sleep_for(std::chrono::milliseconds(10));
  }
  EXPECT_EQ(timers.phases()[0].calls, 3);
  EXPECT_GE(timers.seconds("sleep"), 0.030);
}

TEST(PhaseTimers, TimeRunsTheStageOnceAsOneCallAndReturnsItsValue) {
  PhaseTimers timers;
  int runs = 0;
  timers.time("void stage", [&] { ++runs; });
  const int value = timers.time("valued stage", [&] {
    std::this_thread::sleep_for(std::chrono::milliseconds(10));
    return ++runs * 21;
  });
  EXPECT_EQ(runs, 2);
  EXPECT_EQ(value, 42);
  ASSERT_EQ(timers.phases().size(), 2u);
  EXPECT_EQ(timers.phases()[0].name, "void stage");
  EXPECT_EQ(timers.phases()[0].calls, 1);
  EXPECT_EQ(timers.phases()[1].calls, 1);
  EXPECT_GE(timers.seconds("valued stage"), 0.010);
}

TEST(PhaseTimers, TimeCountsAStageThatThrows) {
  PhaseTimers timers;
  EXPECT_THROW(timers.time("failing", []() -> int { throw std::runtime_error("stop"); }),
               std::runtime_error);
  EXPECT_EQ(timers.phases().at(0).calls, 1);
}

TEST(PhaseTimers, SummaryTableHasTotalsMeansAndShares) {
  PhaseTimers timers;
  timers.add("momentum predictor", 3.0);
  timers.add("momentum predictor", 1.0);
  timers.add("output", 0.002);
  const std::string table = timers.summary_table(8.0);
  EXPECT_NE(table.find("momentum predictor         2       4.000       2.000 s   50.0%"),
            std::string::npos)
      << table;
  EXPECT_NE(table.find("output                     1       0.002      2.000 ms    0.0%"),
            std::string::npos)
      << table;
  EXPECT_NE(table.find("wall                               8.000"), std::string::npos) << table;
}

}  // namespace
}  // namespace frazil
