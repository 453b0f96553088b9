#pragma once
// One solver instance (problem, workspace, solution) at compile-time capacities, for the tests.
// Large: allocate it once per test (before any no-allocation scope), never on the stack.
#include "solvers/qp/dense_qp.hpp"

namespace cocarry::qp::test {

template <typename S, int N, int E, int M>
struct Fixture {
  Problem<S, N, E, M> p;
  Workspace<S, N, E, M> ws;
  Solution<S, N, E, M> sol;
};

}  // namespace cocarry::qp::test
