// The controller's frame table and the table checks (fw/exec/frame_table.hpp, table_check.hpp).
#include <gtest/gtest.h>

#include "fw/exec/frame_table.hpp"
#include "fw/exec/table_check.hpp"

namespace {

using namespace cocarry;
using namespace cocarry::exec;
using core::Nanoseconds;

constexpr Nanoseconds us(std::int64_t v) { return Nanoseconds::from_micros(v); }

TEST(ControllerFrameTable, IsAcceptedAndInTheDocumentedOrder) {
  const TableCheck c = check_frame_table(kControllerFrameTable, kControllerFrameTableSize, ExecSettings{});
  EXPECT_EQ(c.status, Status::kOk) << to_string(c.error) << " at " << c.index;
  const TaskId order[] = {TaskId::kBoardRead, TaskId::kEstimation, TaskId::kMode,     TaskId::kWpg,
                          TaskId::kWholeBody, TaskId::kBoardWrite, TaskId::kTelemetry};
  ASSERT_EQ(kControllerFrameTableSize, 7);
  for (int i = 0; i < 7; ++i) {
    EXPECT_EQ(kControllerFrameTable[i].id, order[i]) << i;
    EXPECT_STREQ(kControllerFrameTable[i].name, to_string(order[i]));
  }
}

TEST(ControllerFrameTable, WpgOncePerMajorFrameInSlotZeroEverythingElseEveryFrame) {
  for (const TaskSpec& t : kControllerFrameTable) {
    int runs = 0;
    for (std::uint32_t m = 0; m < 20; ++m) runs += scheduled_in(t, m) ? 1 : 0;
    if (t.id == TaskId::kWpg) {
      EXPECT_EQ(runs, 1);
      EXPECT_TRUE(scheduled_in(t, 0));
      EXPECT_EQ(t.policy, OverrunPolicy::kKeepPreviousPlan);
    } else {
      EXPECT_EQ(runs, 20) << t.name;
    }
  }
  EXPECT_EQ(kMinorPeriod, Nanoseconds(5000000));
  EXPECT_EQ(kMinorPerMajor, 20u);
}

TEST(ControllerFrameTable, BudgetsFitTheFivemsPeriodInEveryMinorFrame) {
  // 500 + 200 + 100 + 1500 + 2000 + 300 + 100 us in the major tick, 3200 us in the others.
  EXPECT_EQ(frame_budget(kControllerFrameTable, kControllerFrameTableSize, 0), us(4700));
  for (std::uint32_t m = 1; m < 20; ++m) EXPECT_EQ(frame_budget(kControllerFrameTable, kControllerFrameTableSize, m), us(3200));
}

// A valid three-task table the failure cases below each break in one way.
struct Table {
  TaskSpec t[kTaskCount] = {
      {TaskId::kBoardRead, "r", us(100), 1, 0, OverrunPolicy::kCount},
      {TaskId::kWpg, "w", us(1000), 20, 0, OverrunPolicy::kKeepPreviousPlan},
      {TaskId::kBoardWrite, "x", us(100), 1, 0, OverrunPolicy::kCount},
  };
  int n = 3;
  TableCheck check(const ExecSettings& s = {}) const { return check_frame_table(t, n, s); }
};

void expect_rejected(const TableCheck& c, TableError e, int index) {
  EXPECT_EQ(c.status, Status::kInvalidInput);
  EXPECT_EQ(c.error, e) << "got " << to_string(c.error);
  EXPECT_EQ(c.index, index);
}

TEST(TableCheck, TheBaseTableIsValid) { EXPECT_EQ(Table{}.check().status, Status::kOk); }

TEST(TableCheck, NullOrBadCount) {
  Table a;
  expect_rejected(check_frame_table(nullptr, 3, ExecSettings{}), TableError::kNullTable, -1);
  expect_rejected(check_frame_table(a.t, 0, ExecSettings{}), TableError::kBadCount, -1);
  expect_rejected(check_frame_table(a.t, -2, ExecSettings{}), TableError::kBadCount, -1);
  expect_rejected(check_frame_table(a.t, kTaskCount + 1, ExecSettings{}), TableError::kBadCount, -1);
}

TEST(TableCheck, DuplicateId) {
  Table a;
  a.t[2].id = TaskId::kWpg;
  expect_rejected(a.check(), TableError::kDuplicateId, 2);
}

TEST(TableCheck, IdOutOfTheEnum) {
  Table a;
  a.t[1].id = TaskId::kCount;
  expect_rejected(a.check(), TableError::kBadId, 1);
  a.t[1].id = static_cast<TaskId>(200);
  expect_rejected(a.check(), TableError::kBadId, 1);
}

TEST(TableCheck, OrderOtherThanExecutionOrder) {
  Table a;
  a.t[0].id = TaskId::kBoardWrite;
  a.t[2].id = TaskId::kBoardRead;  // write before read
  expect_rejected(a.check(), TableError::kBadOrder, 1);
}

TEST(TableCheck, NullName) {
  Table a;
  a.t[1].name = nullptr;
  expect_rejected(a.check(), TableError::kNullName, 1);
}

TEST(TableCheck, BudgetZeroOrNegative) {
  Table a;
  a.t[2].budget = Nanoseconds(0);
  expect_rejected(a.check(), TableError::kBadBudget, 2);
  a.t[2].budget = Nanoseconds(-5);
  expect_rejected(a.check(), TableError::kBadBudget, 2);
}

TEST(TableCheck, PeriodZeroOrNotADivisorOfTheMajorFrame) {
  Table a;
  a.t[1].period_minor = 0;
  expect_rejected(a.check(), TableError::kBadPeriod, 1);
  a.t[1].period_minor = 7;
  expect_rejected(a.check(), TableError::kBadPeriod, 1);
  a.t[1].period_minor = 40;
  expect_rejected(a.check(), TableError::kBadPeriod, 1);
  for (std::uint32_t p : {1u, 2u, 4u, 5u, 10u, 20u}) {
    a.t[1].period_minor = p;
    EXPECT_EQ(a.check().status, Status::kOk) << p;
  }
}

TEST(TableCheck, SlotNotBelowPeriod) {
  Table a;
  a.t[1].slot = 20;
  expect_rejected(a.check(), TableError::kBadSlot, 1);
  a.t[1].slot = 19;
  EXPECT_EQ(a.check().status, Status::kOk);
}

TEST(TableCheck, PolicyOutsideTheEnum) {
  Table a;
  a.t[0].policy = static_cast<OverrunPolicy>(9);
  expect_rejected(a.check(), TableError::kBadPolicy, 0);
}

TEST(TableCheck, BudgetsOfOneMinorFrameAboveThePeriod) {
  Table a;
  a.t[1].slot = 7;                // the WPG frame: 100 + w + 100
  a.t[1].budget = us(4800);       // exactly 5000 us: accepted
  EXPECT_EQ(a.check().status, Status::kOk);
  a.t[1].budget = us(4801);       // 5001 us in minor frame 7 only
  expect_rejected(a.check(), TableError::kFrameOverBudget, 7);
  a.t[1].budget = Nanoseconds::max();  // saturating sum, still rejected
  expect_rejected(a.check(), TableError::kFrameOverBudget, 7);
}

TEST(TableCheck, SettingsOutOfRange) {
  Table a;
  ExecSettings s;
  s.gross_overrun_factor = 0;
  expect_rejected(a.check(s), TableError::kBadSettings, -1);
  s = ExecSettings{};
  s.gross_overrun_factor = ExecSettings::kMaxGrossOverrunFactor + 1;
  expect_rejected(a.check(s), TableError::kBadSettings, -1);
  s = ExecSettings{};
  s.watchdog_timeout = kMinorPeriod;  // must exceed one period
  expect_rejected(a.check(s), TableError::kBadSettings, -1);
  s.watchdog_timeout = Nanoseconds::from_millis(1001);
  expect_rejected(a.check(s), TableError::kBadSettings, -1);
  s.watchdog_timeout = kMinorPeriod + Nanoseconds(1);
  EXPECT_EQ(a.check(s).status, Status::kOk);
}

}  // namespace
