// Cost of the per-task bookkeeping on the 5 ms tick: PerfCounter::record and an SPSC
// push + pop of a telemetry-sized record.
#include <benchmark/benchmark.h>

#include <cstdint>

#include "fw/core/perf_counter.hpp"
#include "fw/core/spsc_ring.hpp"

namespace {

using cocarry::core::Nanoseconds;

void BM_PerfCounterRecord(benchmark::State& state) {
  cocarry::core::PerfCounter counter("bench", Nanoseconds::from_millis(5));
  std::int64_t d = 1234567;
  for (auto _ : state) {
    counter.record(Nanoseconds(d));
    d = (d * 1103515245 + 12345) & 0x3FFFFFF;  // vary the bin (0..67 ms)
    benchmark::DoNotOptimize(counter);
  }
}
BENCHMARK(BM_PerfCounterRecord);

struct Telemetry {
  double data[64];  // 512 bytes, about one telemetry record
};

void BM_SpscPushPop512B(benchmark::State& state) {
  static cocarry::core::SpscRing<Telemetry, 64> ring;
  Telemetry t{};
  for (auto _ : state) {
    benchmark::DoNotOptimize(ring.push(t));
    benchmark::DoNotOptimize(ring.pop(t));
  }
}
BENCHMARK(BM_SpscPushPop512B);

}  // namespace

BENCHMARK_MAIN();
