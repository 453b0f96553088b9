#include "fw/exec/table_check.hpp"

namespace cocarry::exec {
namespace {

constexpr TableCheck fail(TableError e, int index) { return TableCheck{Status::kInvalidInput, e, index}; }

bool policy_valid(OverrunPolicy p) {
  return p == OverrunPolicy::kCount || p == OverrunPolicy::kKeepPreviousPlan || p == OverrunPolicy::kSafeStop;
}

}  // namespace

core::Nanoseconds frame_budget(const TaskSpec* table, int n, std::uint32_t minor_index) {
  core::Nanoseconds sum{0};
  if (table == nullptr) return sum;
  for (int i = 0; i < n && i < kTaskCount; ++i) {
    if (scheduled_in(table[i], minor_index)) sum += table[i].budget;
  }
  return sum;
}

TableCheck check_frame_table(const TaskSpec* table, int n, const ExecSettings& settings) {
  if (!ok(settings.validate())) return fail(TableError::kBadSettings, -1);
  if (table == nullptr) return fail(TableError::kNullTable, -1);
  if (n <= 0 || n > kTaskCount) return fail(TableError::kBadCount, -1);
  bool seen[kTaskCount] = {};
  int previous = -1;
  for (int i = 0; i < n; ++i) {
    const TaskSpec& t = table[i];
    const int id = index_of(t.id);
    if (id < 0 || id >= kTaskCount) return fail(TableError::kBadId, i);
    if (seen[id]) return fail(TableError::kDuplicateId, i);
    seen[id] = true;
    if (id < previous) return fail(TableError::kBadOrder, i);
    previous = id;
    if (t.name == nullptr) return fail(TableError::kNullName, i);
    if (t.budget.count() <= 0) return fail(TableError::kBadBudget, i);
    if (t.period_minor == 0 || kMinorPerMajor % t.period_minor != 0) return fail(TableError::kBadPeriod, i);
    if (t.slot >= t.period_minor) return fail(TableError::kBadSlot, i);
    if (!policy_valid(t.policy)) return fail(TableError::kBadPolicy, i);
  }
  for (std::uint32_t m = 0; m < kMinorPerMajor; ++m) {
    if (frame_budget(table, n, m) > kMinorPeriod) return fail(TableError::kFrameOverBudget, static_cast<int>(m));
  }
  return TableCheck{};
}

}  // namespace cocarry::exec
