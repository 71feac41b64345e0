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
  /// Frames go to `dir`/`stem`_NNNNN.vtu, the index to `dir`/`stem`.pvd. Frames of an
  /// earlier run with the same stem are removed (they would otherwise look like ours).
  VtkSeriesWriter(std::string dir, std::string stem);
  /// Writes one frame at time t. Throws NumericalError when the drawing holds a value
  /// that is not finite (nothing is written then) and std::runtime_error on I/O errors.
  /// The index is rewritten atomically, at most every 0.2 s of wall time (so a run of
  /// many small frames does not rewrite it quadratically often) and by flush().
  void write(double t, const Drawing& d);
  /// Rewrites the index if frames were added since it was last written.
  void flush();
  std::string pvdPath() const { return dir_ + "/" + stem_ + ".pvd"; }
  int frames() const { return static_cast<int>(times_.size()); }

 private:
  void writeIndex();
  std::string dir_, stem_;
  std::vector<double> times_;
  std::vector<std::string> files_;
  std::size_t indexed_ = 0;  // frames listed in the .pvd on disk
  double lastIndex_ = -1e300;
  std::string xml_, data_;  // the frame being written (capacity kept between frames)
};

}  // namespace slidebeam
