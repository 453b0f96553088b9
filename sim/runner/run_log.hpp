#pragma once
// The run's log: one row per logged controller tick, written as CSV (docs/sim.md lists the
// columns). Values are printed with 17 significant digits so two identical runs give identical files.
#include <string>
#include <vector>

namespace cocarry::sim {

class RunLog {
 public:
  void set_columns(std::vector<std::string> names) { columns_ = std::move(names); }
  const std::vector<std::string>& columns() const { return columns_; }
  void add_row(std::vector<double> row) { rows_.push_back(std::move(row)); }
  const std::vector<std::vector<double>>& rows() const { return rows_; }
  int column(const std::string& name) const;  ///< -1 if absent
  std::string to_csv() const;
  bool write_csv(const std::string& path) const;

 private:
  std::vector<std::string> columns_;
  std::vector<std::vector<double>> rows_;
};

}  // namespace cocarry::sim
