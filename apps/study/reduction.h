// Reductions of a study: scalar expressions over the sensor columns of one run, such as
// max(abs(mid.u2)), last(tip.u1), at(2.5, tip.u2), rms(x) or min(x)/max(y). Columns and
// `t` are time series; arithmetic works element by element (a scalar broadcasts);
// max, min, mean, rms, first, last and at(time, series) reduce a series to a number;
// abs, sqrt, exp, log, sin, cos apply element by element. Empty sensor cells (NaN) are
// skipped by the reducing functions.
#pragma once
#include <memory>
#include <string>
#include <vector>

#include "output/sensor_table.h"

namespace slidebeam::study {

class Reduction {
 public:
  /// Parses `text` and checks it against the sensor columns (InputError naming the
  /// expression and what is wrong: syntax, an unknown column with a suggestion, or a
  /// result that is a time series rather than a number).
  Reduction(std::string name, std::string text, const std::vector<std::string>& columns);
  ~Reduction();
  Reduction(Reduction&&) noexcept;
  const std::string& name() const { return name_; }
  const std::string& text() const { return text_; }
  /// The value for one run's sensors (NaN when undefined, e.g. at() outside the run).
  double evaluate(const SensorTable& sensors) const;

  struct Node;

 private:
  std::string name_, text_;
  std::unique_ptr<Node> root_;
};

/// Reads a sensors.csv written by slidebeam (empty cells are NaN). Throws InputError.
SensorTable readSensorsCsv(const std::string& path);

}  // namespace slidebeam::study
