// The state and transition tables are complete and consistent: checked by walking the data with
// the test's own graph search, against expectations written from the spec (Fig. 3, Sect. 4.3).
#include <gtest/gtest.h>

#include <cstring>
#include <set>
#include <utility>

#include "fw/app/mode.hpp"
#include "fw/fsm/states.hpp"
#include "fw/fsm/transitions.hpp"
#include "fw/fsm/wbc_mapping.hpp"

namespace {

using namespace cocarry::fsm;

constexpr int idx(State s) { return static_cast<int>(s); }

bool is_safe(State s) { return s == State::kSafeStop || s == State::kSafeHold; }
bool holds(State s) { return s == State::kLift || s == State::kCarry || s == State::kPlace || s == State::kSafeHold; }

TEST(StateTable, RowsAreInStateOrderWithDistinctNames) {
  std::set<std::string> names;
  for (int i = 0; i < kStateCount; ++i) {
    EXPECT_EQ(idx(kStates[i].state), i);
    EXPECT_TRUE(names.insert(to_string(kStates[i].state)).second) << to_string(kStates[i].state);
  }
}

TEST(StateTable, EachStateSelectsTheSpecsProblemWpgAndHold) {
  struct Expected {
    State s;
    SubtaskProblem problem;
    WpgSelection wpg;
    bool hold;
    bool walking;
  };
  // Sect. 4.3: walking DS/SS (44/45), pregrasp/release (46), squeeze (47), lift/place (48),
  // holding while walking (49/50); pregrasp, squeeze, release, lift, place stand in DS (Sect. 2.2).
  const Expected expected[] = {
      {State::kIdle, SubtaskProblem::kDoubleSupport, WpgSelection::kStand, false, false},
      {State::kWalkToObject, SubtaskProblem::kDoubleSupport, WpgSelection::kLead, false, true},
      {State::kPregrasp, SubtaskProblem::kPregrasp, WpgSelection::kStand, false, false},
      {State::kSqueeze, SubtaskProblem::kSqueeze, WpgSelection::kStand, false, false},
      {State::kLift, SubtaskProblem::kHoldLift, WpgSelection::kStand, true, false},
      {State::kCarry, SubtaskProblem::kHoldDoubleSupport, WpgSelection::kByRole, true, true},
      {State::kPlace, SubtaskProblem::kHoldPlace, WpgSelection::kStand, true, false},
      {State::kRelease, SubtaskProblem::kRelease, WpgSelection::kStand, false, false},
      {State::kSafeStop, SubtaskProblem::kDoubleSupport, WpgSelection::kStand, false, true},
      {State::kSafeHold, SubtaskProblem::kHoldDoubleSupport, WpgSelection::kStand, true, true},
  };
  ASSERT_EQ(sizeof(expected) / sizeof(expected[0]), static_cast<std::size_t>(kStateCount));
  for (const Expected& e : expected) {
    const StateSpec& s = state_spec(e.s);
    EXPECT_EQ(s.problem, e.problem) << to_string(e.s);
    EXPECT_EQ(s.wpg, e.wpg) << to_string(e.s);
    EXPECT_EQ(s.holds_object, e.hold) << to_string(e.s);
    EXPECT_EQ(s.walking, e.walking) << to_string(e.s);
    EXPECT_EQ(s.safe, is_safe(e.s)) << to_string(e.s);
  }
}

TEST(StateTable, SupportPhaseResolvesWalkingProblems) {
  using P = SubtaskProblem;
  using SP = cocarry::wpg::SupportPhase;
  EXPECT_EQ(resolve_support(P::kDoubleSupport, SP::kLeftSingleSupport), P::kLeftSingleSupport);
  EXPECT_EQ(resolve_support(P::kDoubleSupport, SP::kRightSingleSupport), P::kRightSingleSupport);
  EXPECT_EQ(resolve_support(P::kDoubleSupport, SP::kDoubleSupport), P::kDoubleSupport);
  EXPECT_EQ(resolve_support(P::kHoldDoubleSupport, SP::kLeftSingleSupport), P::kHoldLeftSingleSupport);
  EXPECT_EQ(resolve_support(P::kHoldDoubleSupport, SP::kRightSingleSupport), P::kHoldRightSingleSupport);
  EXPECT_EQ(resolve_support(P::kHoldDoubleSupport, SP::kDoubleSupport), P::kHoldDoubleSupport);
  EXPECT_EQ(resolve_support(P::kSqueeze, SP::kLeftSingleSupport), P::kSqueeze);
}

TEST(StateTable, ProblemsMapOntoTheWholeBodyControllersStatesByName) {
  for (int i = 0; i < static_cast<int>(SubtaskProblem::kCount); ++i) {
    const auto p = static_cast<SubtaskProblem>(i);
    EXPECT_STREQ(to_string(p), cocarry::wbc::to_string(to_wbc_state(p)));
  }
}

TEST(StateTable, BehaviourMatchesTheAppsModeCommand) {
  using AB = cocarry::app::Behaviour;
  const std::pair<Behaviour, AB> pairs[] = {
      {Behaviour::kStand, AB::kStand}, {Behaviour::kLead, AB::kLead}, {Behaviour::kFollow, AB::kFollow}};
  for (const auto& [f, a] : pairs) {
    EXPECT_EQ(static_cast<int>(f), static_cast<int>(a));
    EXPECT_STREQ(to_string(f), cocarry::app::to_string(a));
  }
}

// --- transitions ---

TEST(TransitionTable, EveryStateIsReachableFromIdle) {
  bool seen[kStateCount] = {};
  State queue[kStateCount];
  int head = 0, tail = 0;
  queue[tail++] = State::kIdle;
  seen[idx(State::kIdle)] = true;
  while (head < tail) {
    const State s = queue[head++];
    for (const Transition& t : kTransitions) {
      if (t.from == s && !seen[idx(t.to)]) {
        seen[idx(t.to)] = true;
        queue[tail++] = t.to;
      }
    }
  }
  for (int i = 0; i < kStateCount; ++i) EXPECT_TRUE(seen[i]) << to_string(static_cast<State>(i));
}

TEST(TransitionTable, EveryStateLeadsBackToIdle) {
  // Reverse search from idle: no state is a dead end (safe states too, via the reset).
  bool reaches[kStateCount] = {};
  reaches[idx(State::kIdle)] = true;
  for (int pass = 0; pass < kStateCount; ++pass) {
    for (const Transition& t : kTransitions) {
      if (reaches[idx(t.to)]) reaches[idx(t.from)] = true;
    }
  }
  for (int i = 0; i < kStateCount; ++i) EXPECT_TRUE(reaches[i]) << to_string(static_cast<State>(i));
}

TEST(TransitionTable, NominalExitsFollowFigure3) {
  const State order[] = {State::kIdle,  State::kWalkToObject, State::kPregrasp, State::kSqueeze, State::kLift,
                         State::kCarry, State::kPlace,        State::kRelease,  State::kIdle};
  for (std::size_t i = 0; i + 1 < sizeof(order) / sizeof(order[0]); ++i) {
    int nominal = 0;
    for (const Transition& t : kTransitions) {
      if (t.from == order[i] && !is_fault(t.guard)) {
        ++nominal;
        EXPECT_EQ(t.to, order[i + 1]) << to_string(order[i]);
      }
    }
    EXPECT_EQ(nominal, 1) << to_string(order[i]) << ": one nominal exit, so no two can fire together";
  }
}

TEST(TransitionTable, EveryActiveStateHasItsFaultExitsToTheRightSafeState) {
  for (int i = 0; i < kStateCount; ++i) {
    const auto s = static_cast<State>(i);
    if (is_safe(s)) continue;
    // QP, sensor and force faults apply everywhere; let-go where the partner shares the load.
    const bool let_go_applies = s == State::kLift || s == State::kCarry;
    for (int f = 0; f < kFaultCount; ++f) {
      const auto g = static_cast<Guard>(f);
      int rows = 0;
      for (const Transition& t : kTransitions) {
        if (t.from != s || t.guard != g) continue;
        ++rows;
        EXPECT_EQ(t.to, holds(s) ? State::kSafeHold : State::kSafeStop) << to_string(s) << " " << to_string(g);
        EXPECT_FALSE(t.requires_double_support) << "a fault never waits: " << to_string(s);
      }
      const bool expected = g != Guard::kPartnerLetGo || let_go_applies;
      EXPECT_EQ(rows, expected ? 1 : 0) << to_string(s) << " " << to_string(g);
    }
  }
}

TEST(TransitionTable, SafeStatesHaveNoFaultExitAndOneReset) {
  for (State s : {State::kSafeStop, State::kSafeHold}) {
    int resets = 0;
    for (const Transition& t : kTransitions) {
      if (t.from != s) continue;
      EXPECT_FALSE(is_fault(t.guard)) << to_string(s);
      if (t.guard == Guard::kResetRequested) ++resets;
    }
    EXPECT_EQ(resets, 1);
  }
  // Reset with the object still held puts it down first; empty-handed goes back to idle.
  for (const Transition& t : kTransitions) {
    if (t.from == State::kSafeHold) {
      EXPECT_EQ(t.to, State::kPlace);
    }
    if (t.from == State::kSafeStop) {
      EXPECT_EQ(t.to, State::kIdle);
    }
  }
}

TEST(TransitionTable, PriorityIsFaultsFirstInFaultOrderAndNoDuplicateRows) {
  std::set<std::pair<int, int>> rows;
  for (int i = 0; i < kTransitionCount; ++i) {
    const Transition& t = kTransitions[i];
    EXPECT_TRUE(rows.insert({idx(t.from), static_cast<int>(t.guard)}).second)
        << "duplicate " << to_string(t.from) << " " << to_string(t.guard);
    // Every earlier row of the same state is a fault of higher priority.
    for (int j = 0; j < i; ++j) {
      const Transition& u = kTransitions[j];
      if (u.from != t.from) continue;
      EXPECT_TRUE(is_fault(u.guard)) << to_string(t.from) << ": a nominal row precedes " << to_string(t.guard);
      EXPECT_LT(static_cast<int>(u.guard), static_cast<int>(t.guard)) << to_string(t.from);
    }
  }
}

TEST(TransitionTable, RowsOfAStateAreContiguous) {
  bool closed[kStateCount] = {};
  for (int i = 0; i < kTransitionCount; ++i) {
    const State s = kTransitions[i].from;
    EXPECT_FALSE(closed[idx(s)]) << to_string(s) << " rows are split";
    if (i + 1 < kTransitionCount && kTransitions[i + 1].from != s) closed[idx(s)] = true;
  }
}

TEST(TransitionTable, NominalRowsWaitForDoubleSupportExactlyWhenTheWpgOrContactsChange) {
  for (const Transition& t : kTransitions) {
    if (is_fault(t.guard)) continue;
    const StateSpec& a = state_spec(t.from);
    const StateSpec& b = state_spec(t.to);
    const bool changes = a.wpg != b.wpg || a.walking != b.walking;
    EXPECT_EQ(t.requires_double_support, changes) << to_string(t.from) << " -> " << to_string(t.to);
  }
}

}  // namespace
