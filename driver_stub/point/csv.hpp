// CSV output of `ver point`: one '#' header line naming every column with its unit
// (name_unit, as the other ver CSVs), then one row per accepted step, the initial state first.
// Numbers are written with 17 significant digits, so they read back to the same doubles.
#pragma once

#include <ostream>
#include <string>
#include <vector>

#include "driver_stub/point/energy_balance.hpp"
#include "driver_stub/point/integrator.hpp"

namespace ver::point {

/// The column names, in order.
const std::vector<std::string>& csv_columns();

/// "# t_s,dt_s,...\n"
std::string csv_header();

/// One row, newline-terminated.
std::string csv_row(const Row& row);

/// The energy-balance inputs of a row: the same values the CSV writes.
BalanceRow balance_row(const Row& row);

/// A sink that writes the header at construction and each row to `out`.
class CsvWriter {
 public:
  explicit CsvWriter(std::ostream& out);
  void operator()(const Row& row);

 private:
  std::ostream* out_;
};

}  // namespace ver::point
