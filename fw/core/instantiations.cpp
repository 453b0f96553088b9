// Compiles every fw/core header under the firmware flags (-Werror -Wconversion -Wshadow
// -Wdouble-promotion, no exceptions, no RTTI) and instantiates the templates for the scalars
// the firmware ships (double, float) and for Fixed64, so that warnings and target problems
// (e.g. Cortex-R5, no __int128) show up in the core library's own build.
#include "fw/core/fixed_matrix.hpp"
#include "fw/core/fixed_point.hpp"
#include "fw/core/perf_counter.hpp"
#include "fw/core/spsc_ring.hpp"
#include "fw/core/static_vector.hpp"
#include "fw/core/time.hpp"
#include "fw/core/status.hpp"

namespace cocarry::core {

template class StaticVector<int, 4>;
template class StaticVector<double, 4>;

/// Instantiation anchors with external linkage: Q32.32 arithmetic and matrix code as shipped.
Fixed64 fixed_point_smoke(Fixed64 a, Fixed64 b) { return sqrt(abs(a * b / (a - b) + a)); }
Eigen::Matrix<Fixed64, 3, 1> fixed_point_matvec(const Eigen::Matrix<Fixed64, 3, 3>& m, const Eigen::Matrix<Fixed64, 3, 1>& x) {
  Eigen::Matrix<Fixed64, 3, 1> y;
  y.noalias() = m * x;
  return y;
}
Status fixed_capacity_smoke(FixedCapacityMatrix<double, 6, 6>& m, FixedCapacityVector<float, 8>& v) {
  const Status s = resize_checked(m, 4, 5);
  if (!ok(s)) return s;
  return all_finite(v) ? resize_checked(v, 3) : Status::kInvalidInput;
}

}  // namespace cocarry::core

namespace cocarry::core {
template class BasicTickCounter<kControlPeriod.count(), kMinorPerMajor>;  // = TickCounter
}  // namespace cocarry::core

namespace cocarry::core {
template class SpscRing<std::uint64_t, 64>;
}  // namespace cocarry::core
