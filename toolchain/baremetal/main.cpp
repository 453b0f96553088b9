// Link-test image main: exercises fw/core and the cyclic executive (fw/exec) on the target so
// that their code is known to run without an OS or heap. Every firmware library of the build is
// linked in whole (COCARRY_BAREMETAL_LIBS, --whole-archive, no section GC), so any heap,
// exception or OS dependency anywhere in the firmware is a link error of this image.
#include <cstdint>

#include "fw/core/fixed_point.hpp"
#include "fw/core/perf_counter.hpp"
#include "fw/core/spatial.hpp"
#include "fw/core/spsc_ring.hpp"
#include "fw/core/static_vector.hpp"
#include "fw/exec/executive.hpp"
#include "fw/exec/simulated_clock.hpp"

namespace {
cocarry::core::SpscRing<std::uint32_t, 16> g_ring;
cocarry::core::PerfCounter g_counter("linktest", cocarry::core::Nanoseconds::from_millis(5));
volatile std::int64_t g_sink;

// One major frame of the controller's frame table on the target, a simulated 40 us per task.
struct LinktestApp {
  cocarry::exec::SimulatedClock* clock;
  cocarry::Status run_task(cocarry::exec::TaskId, const cocarry::exec::FrameContext&) {
    clock->advance(cocarry::core::Nanoseconds::from_micros(40));
    return cocarry::Status::kOk;
  }
  void enter_safe_stop(cocarry::exec::SafeStopReason) {}
};
cocarry::exec::SimulatedClock g_clock;
cocarry::exec::Executive<cocarry::exec::SimulatedClock> g_exec;
}  // namespace

int main() {
  using cocarry::core::Fixed64;
  const Fixed64 r = sqrt(Fixed64(2) * Fixed64(8)) / Fixed64(3);
  cocarry::core::StaticVector<double, 4> v;
  (void)v.push_back(1.5);
  const cocarry::core::Transform<double> X{cocarry::core::so3_exp(cocarry::core::Vector3<double>(0.1, 0.2, 0.3)),
                                           cocarry::core::Vector3<double>(1.0, 0.0, 0.0)};
  const cocarry::core::Motion<double> m = X.act(cocarry::core::Motion<double>{});
  (void)g_ring.push(7u);
  std::uint32_t out = 0;
  (void)g_ring.pop(out);
  g_counter.record(cocarry::core::Nanoseconds(1200));
  LinktestApp app{&g_clock};
  if (ok(g_exec.configure(cocarry::exec::kControllerFrameTable, cocarry::exec::kControllerFrameTableSize,
                          cocarry::exec::ExecSettings{}, g_clock))) {
    for (std::uint32_t i = 0; i < cocarry::exec::kMinorPerMajor; ++i) {
      (void)g_exec.run_frame(app, cocarry::core::TickCounter(g_exec.ticks()).start());
      g_clock.advance(cocarry::core::Nanoseconds::from_millis(4));
    }
  }
  g_sink = static_cast<std::int64_t>(g_exec.ticks()) + r.raw() + static_cast<std::int64_t>(v[0] + m.v.norm()) + out + static_cast<std::int64_t>(g_counter.count());
  return 0;
}
