// The ParaView series: one .vtu per frame and a .pvd index rewritten (atomically) after
// every frame, so the series is valid even if the run is interrupted. The only part of
// slidebeam that includes VTK headers is vtk_writer.cpp.
#pragma once
#include <string>
#include <vector>

#include "core/drawing.h"

namespace slidebeam {

class VtkSeriesWriter {
 public:
  /// Frames go to `dir`/`stem`_NNNNN.vtu, the index to `dir`/`stem`.pvd.
  VtkSeriesWriter(std::string dir, std::string stem);
  /// Writes one frame at time t and updates the index. Throws std::runtime_error.
  void write(double t, const Drawing& d);
  std::string pvdPath() const { return dir_ + "/" + stem_ + ".pvd"; }
  int frames() const { return static_cast<int>(times_.size()); }

 private:
  void writeIndex() const;
  std::string dir_, stem_;
  std::vector<double> times_;
  std::vector<std::string> files_;
};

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
