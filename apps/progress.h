// Progress reporting on stderr: a bar with ETA on a terminal, one line per 10% otherwise,
// nothing when quiet.
#pragma once
#include <chrono>
#include <string>

namespace slidebeam {

class Progress {
 public:
  Progress(bool quiet, std::string label);
  /// Reports a fraction in [0, 1] of the current analysis at time t.
  void update(double fraction, double t);
  /// Ends the current bar (newline on terminals).
  void done();

 private:
  bool quiet_, tty_;
  std::string label_;
  int lastDecile_ = -1;
  double lastDraw_ = -1;
  std::chrono::steady_clock::time_point start_;
};

}  // namespace slidebeam
