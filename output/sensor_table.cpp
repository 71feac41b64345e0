#include "output/sensor_table.h"

#include "core/errors.h"

namespace slidebeam {

void SensorTable::addRow(double t, const std::vector<double>& values) {
  require(values.size() == columns_.size(), "SensorTable::addRow: wrong number of values");
  t_.push_back(t);
  rows_.push_back(values);
}

std::vector<double> SensorTable::column(const std::string& name) const {
  if (name == "t") return t_;
  for (std::size_t j = 0; j < columns_.size(); ++j)
    if (columns_[j] == name) {
      std::vector<double> v;
      v.reserve(rows_.size());
      for (const auto& r : rows_) v.push_back(r[j]);
      return v;
    }
  throw PreconditionError("SensorTable: no column '" + name + "'");
}

double SensorTable::last(const std::string& name) const {
  require(!t_.empty(), "SensorTable::last: no rows");
  return column(name).back();
}

}  // namespace slidebeam
