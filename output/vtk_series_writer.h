// The ParaView series: one .vtu per frame (VTK XML UnstructuredGrid, raw appended
// binary, written in one piece) and a .pvd index rewritten atomically after every frame,
// so the series is valid even if the run is interrupted. The format is written here
// directly: VTK's own writer costs 2-3 ms per frame on this machine kind (pipeline,
// threaded range computation, many small writes), ~20x more than the data; every test
// reads the frames back with VTK's XML readers (vtk_reader.h).
#pragma once
#include <string>
#include <vector>

#include "output/drawing.h"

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

}  // namespace slidebeam
