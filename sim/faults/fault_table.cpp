#include "sim/faults/fault_table.hpp"

#include <cstring>

namespace cocarry::faults {

namespace {
constexpr bool names_unique() {
  for (std::size_t i = 0; i < kFaultTableSize; ++i)
    for (std::size_t j = i + 1; j < kFaultTableSize; ++j) {
      const char* a = kFaults[i].name;
      const char* b = kFaults[j].name;
      std::size_t k = 0;
      while (a[k] != '\0' && a[k] == b[k]) ++k;
      if (a[k] == b[k]) return false;
    }
  return true;
}
// A fault the FSM must take is detected by that transition, and only such a row names a fault.
constexpr bool detections_consistent() {
  for (const FaultSpec& f : kFaults)
    if ((f.detect == Detect::kFsmFault) != (f.fsm_fault != fsm::Fault::kNone) || f.phases == 0 || !(f.duration_s > 0))
      return false;
  return true;
}
static_assert(names_unique(), "fault names must be unique (rows are selected by name)");
static_assert(detections_consistent(), "fault table: detect / fsm_fault / phases / duration inconsistent");
}  // namespace

const FaultSpec* find_fault(const char* name) {
  for (const FaultSpec& f : kFaults)
    if (std::strcmp(f.name, name) == 0) return &f;
  return nullptr;
}

}  // namespace cocarry::faults
