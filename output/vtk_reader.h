// Reading the ParaView series back with VTK's own XML readers (tests and tools). This is
// the one translation unit that includes VTK headers.
#pragma once
#include <string>
#include <utility>
#include <vector>

namespace slidebeam {

/// What a written .vtu contains, read back with VTK's own XML reader (for tests).
struct VtuSummary {
  int points = 0, cells = 0;
  std::vector<std::string> pointArrays, cellArrays;
  std::vector<double> x, y;  ///< point coordinates
  /// Values of a point array (first component), empty if absent.
  std::vector<double> pointArray(const std::string& name) const;
  std::vector<std::pair<std::string, std::vector<double>>> pointData;
};
/// Throws std::runtime_error if the file cannot be read.
VtuSummary readVtu(const std::string& path);
/// File names listed by a .pvd index, read with VTK's XML parser.
std::vector<std::string> readPvdFiles(const std::string& path);

}  // namespace slidebeam
