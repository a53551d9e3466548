#pragma once
// Named columns of equal length with a unit and a description each: the
// per-frame series of granvdw-analyze, written alike to HDF5 (one dataset per
// column) and CSV (one column each).
#include <deque>
#include <string>
#include <string_view>
#include <vector>

namespace granvdw::io {

struct Column {
  std::string name;
  std::string unit;  // "1" for dimensionless quantities
  std::string description;
  bool integer = false;  // counts and indices, written as integers
  std::vector<double> values;
};

class Table {
 public:
  // The column stays where it is as more are added (a deque), so the
  // reference can be filled later.
  Column& add(std::string name, std::string unit, std::string description, bool integer = false);
  const std::deque<Column>& columns() const { return columns_; }
  Column& operator[](std::string_view name);
  const Column& operator[](std::string_view name) const;
  std::size_t rows() const { return columns_.empty() ? 0 : columns_.front().values.size(); }

 private:
  std::deque<Column> columns_;
};

// One CSV file of the columns of all `tables` side by side (equal row counts),
// with a header line of their names.
void write_csv(const std::string& path, const std::vector<const Table*>& tables);

}  // namespace granvdw::io
