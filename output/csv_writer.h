// sensors.csv: one header line starting with `t`, then one row per output step, numbers
// with 12 significant digits, flushed after every row so an aborted run stays readable.
// NaN (a value not available) is written as an empty cell.
#pragma once
#include <cstdio>
#include <string>
#include <vector>

namespace slidebeam {

/// One CSV field as RFC 4180 writes it: quoted when it holds a comma, a quote or a line
/// break (line breaks become blanks, so that every row is one line).
std::string csvField(const std::string& s);
/// The fields of one CSV line (RFC 4180 quoting).
std::vector<std::string> splitCsvLine(const std::string& line);

class CsvWriter {
 public:
  /// Opens (truncates) `path` and writes the header `first`,columns...; throws
  /// InputError when it cannot be written.
  CsvWriter(const std::string& path, const std::vector<std::string>& columns, const std::string& first = "t");
  ~CsvWriter();
  CsvWriter(const CsvWriter&) = delete;
  CsvWriter& operator=(const CsvWriter&) = delete;
  /// Writes t (the first column's value) and the values (one per column). Throws std::runtime_error on I/O failure.
  void row(double t, const std::vector<double>& values);
  const std::string& path() const { return path_; }
  long rows() const { return rows_; }

 private:
  std::string path_;
  std::FILE* f_ = nullptr;
  std::size_t ncol_;
  long rows_ = 0;
};

}  // namespace slidebeam
