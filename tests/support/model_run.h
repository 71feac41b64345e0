// Running shipped models from tests and reading their sensors.csv.
#pragma once
#include <map>
#include <string>
#include <vector>

#include "output/csv_reader.h"
#include "scene/loader.h"
#include "solvers/eigen_analysis.h"

namespace slidebeam::test {

struct Csv : CsvTable {
  /// Column by name; fails the test (throws) if absent.
  std::vector<double> col(const std::string& name) const;
  std::size_t size() const { return rows.size(); }
};

/// Reads a CSV file with a header through readCsvTable (output/csv_reader.h: RFC 4180
/// quoting, a torn last line left out; cells that are not numbers, such
/// as a study's status and reason, read as NaN).
Csv readCsv(const std::string& path);
/// Rows of a CSV file, or -1 while it does not exist or cannot be read.
long readCsvIfValid(const std::string& path);
/// A number as `--set` text, exactly (17 significant digits).
std::string formatNumber(double x);
/// Absolute path of a file under the source tree ("models/paper/x.xml").
std::string sourcePath(const std::string& rel);
/// Runs a model with overrides into a fresh temporary directory (returned through
/// outDir if given); throws std::runtime_error unless the run exits with 0.
Csv runModel(const std::string& model, const Overrides& overrides = {}, std::string* outDir = nullptr);
/// Loads a model (to modify it before running with runLoaded).
Scene loadModel(const std::string& model, const Overrides& overrides = {});
/// Runs a loaded scene into a fresh temporary directory.
Csv runLoaded(Scene& scene, std::string* outDir = nullptr);
/// Runs a loaded scene in memory (no files) and returns the modes of its last <eigen>;
/// throws std::runtime_error when the run fails or has no eigen analysis.
EigenResult modesOf(Scene& scene);
EigenResult modesOf(const std::string& model, const Overrides& overrides = {});
/// max_i |a_i − b_i| over the common length.
double maxDiff(const std::vector<double>& a, const std::vector<double>& b);
/// A fresh temporary directory.
std::string tempDir(const std::string& prefix);

}  // namespace slidebeam::test
