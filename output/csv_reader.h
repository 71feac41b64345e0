// Reading back the CSV files slidebeam writes (sensors.csv, a study's tables) as numbers:
// one reader for the study's reduction and for the tests.
#pragma once
#include <string>
#include <vector>

namespace slidebeam {

/// A CSV file as numbers: the header's names and one row per complete line, NaN for
/// empty cells and for cells that are not numbers (a study's status and reason).
struct CsvTable {
  std::vector<std::string> header;
  std::vector<std::vector<double>> rows;  ///< each as long as the header
  /// The file's last line had no line end: a row cut short when a run was killed while
  /// writing it. It is not in `rows`.
  bool torn = false;
  /// Index of a column, or -1.
  int column(const std::string& name) const;
};

/// Reads `path` (RFC 4180 quoting; LF or CRLF line ends). A complete line with fewer
/// cells than the header has NaN for the missing ones. Throws InputError when the file
/// cannot be read, has no header, or a complete line has more cells than the header
/// (naming the file and the line).
CsvTable readCsvTable(const std::string& path);

}  // namespace slidebeam
