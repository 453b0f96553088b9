#pragma once
// Validation of a frame table and its settings before the executive accepts them.
#include <cstdint>

#include "fw/core/status.hpp"
#include "fw/exec/frame_table.hpp"
#include "fw/exec/settings.hpp"

namespace cocarry::exec {

enum class TableError : std::uint8_t {
  kNone,
  kNullTable,        ///< table pointer is null
  kBadCount,         ///< n <= 0 or n > kTaskCount
  kBadId,            ///< id >= TaskId::kCount
  kDuplicateId,      ///< an id listed twice
  kBadOrder,         ///< ids not in execution (TaskId) order
  kNullName,         ///< name is null
  kBadBudget,        ///< budget <= 0
  kBadPeriod,        ///< period_minor is 0 or does not divide kMinorPerMajor
  kBadSlot,          ///< slot >= period_minor
  kBadPolicy,        ///< policy value outside the enum
  kFrameOverBudget,  ///< the budgets of one minor frame add up to more than kMinorPeriod
  kBadSettings,      ///< ExecSettings::validate() failed
};

constexpr const char* to_string(TableError e) {
  switch (e) {
    case TableError::kNone: return "none";
    case TableError::kNullTable: return "null_table";
    case TableError::kBadCount: return "bad_count";
    case TableError::kBadId: return "bad_id";
    case TableError::kDuplicateId: return "duplicate_id";
    case TableError::kBadOrder: return "bad_order";
    case TableError::kNullName: return "null_name";
    case TableError::kBadBudget: return "bad_budget";
    case TableError::kBadPeriod: return "bad_period";
    case TableError::kBadSlot: return "bad_slot";
    case TableError::kBadPolicy: return "bad_policy";
    case TableError::kFrameOverBudget: return "frame_over_budget";
    case TableError::kBadSettings: return "bad_settings";
  }
  return "unknown";
}

struct TableCheck {
  Status status = Status::kOk;          ///< kOk or kInvalidInput
  TableError error = TableError::kNone;
  int index = -1;  ///< offending table entry; the minor index for kFrameOverBudget; -1 otherwise
};

/// Checks every rule listed in TableError, first failure reported (entries in table order,
/// then the per-minor-frame budget sums, minor index 0..19).
TableCheck check_frame_table(const TaskSpec* table, int n, const ExecSettings& settings);

/// Sum of the budgets of the tasks scheduled in one minor frame (saturating).
core::Nanoseconds frame_budget(const TaskSpec* table, int n, std::uint32_t minor_index);

}  // namespace cocarry::exec
