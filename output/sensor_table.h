// Sensor values in memory: the same rows as sensors.csv (first column t), for programs
// that build and run a model through the C++ API and read its sensors as arrays.
#pragma once
#include <string>
#include <vector>

namespace slidebeam {

class SensorTable {
 public:
  SensorTable() = default;
  /// Columns without `t`: `<sensor>.<component>`.
  explicit SensorTable(std::vector<std::string> columns) : columns_(std::move(columns)) {}
  void addRow(double t, const std::vector<double>& values);

  const std::vector<std::string>& columns() const { return columns_; }
  std::size_t rows() const { return t_.size(); }
  /// The times of the rows [s] (a static analysis: its start time).
  const std::vector<double>& t() const { return t_; }
  /// Column by name ("tip.u2", or "t"); NaN where not available. Throws
  /// PreconditionError for an unknown name.
  std::vector<double> column(const std::string& name) const;
  /// The value in the last row of a column.
  double last(const std::string& name) const;

 private:
  std::vector<std::string> columns_;
  std::vector<double> t_;
  std::vector<std::vector<double>> rows_;
};

}  // namespace slidebeam
