// configure() and step() never touch the heap: counted by the interposer (alloc_guard) over a
// whole nominal run, a fault, a reset and role changes, for every case.
#include <gtest/gtest.h>

#include "fw/fsm/fsm.hpp"
#include "tests/fsm/fsm_plant.hpp"
#include "toolchain/alloc_guard/alloc_guard.hpp"

namespace {

using namespace cocarry;
using namespace cocarry::fsm;
using cocarry::fsm::testing::Plant;
using cocarry::fsm::testing::resting_object;

Fsm g_fsm;  // .bss, as on the target

TEST(FsmNoAlloc, InterposerIsActive) { EXPECT_TRUE(cocarry::testing::interposer_active()); }

TEST(FsmNoAlloc, ConfigureAndEveryTickOfAllCasesAllocateNothing) {
  for (int k = 0; k < kCaseCount; ++k) {
    const CaseId id = static_cast<CaseId>(k);
    const CarryTask task = default_task(id);
    Plant plant(task, resting_object(id));  // the plant is test code: built before counting
    std::uint64_t allocations = 0;
    int ticks = 0;
    bool left_idle = false;
    {
      cocarry::testing::NoAllocScope guard;
      const Status s = g_fsm.configure(FsmSettings{}, task);
      for (; ticks < 20000 && ok(s); ++ticks) {
        const FsmOutput& o = g_fsm.step(plant.inputs());
        if (o.state != State::kIdle) left_idle = true;
        if (left_idle && o.state == State::kIdle) break;
        plant.advance(o);
        // A role request and a short QP failure on the way (counted, recovered by reset below).
        if (o.state == State::kCarry) {
          plant.inputs().command.role_change = true;
          plant.inputs().command.requested_role = Role::kLeader;
        }
      }
      // A fault and a reset.
      for (int i = 0; i < 4; ++i) {
        plant.advance(g_fsm.output());
        plant.inputs().qp_ok = false;
        g_fsm.step(plant.inputs());
      }
      for (int i = 0; i < 250; ++i) {
        plant.advance(g_fsm.output());
        plant.inputs().command.reset = true;
        g_fsm.step(plant.inputs());
      }
      allocations = guard.allocations();
    }
    EXPECT_EQ(allocations, 0u) << to_string(id);
    EXPECT_TRUE(left_idle) << to_string(id);
    EXPECT_LT(ticks, 20000) << to_string(id);
    EXPECT_EQ(g_fsm.faults().count[static_cast<int>(Fault::kQpFailed)], 1u) << to_string(id);
    EXPECT_EQ(g_fsm.state(), State::kIdle) << to_string(id) << ": reset back to idle";
  }
}

}  // namespace
