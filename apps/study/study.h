// `slidebeam study`: many runs of one scene over varied parameters, each reduced to a
// row of study.csv. Runs are separate processes of the slidebeam program (a crash of
// one run is recorded and the study goes on), scheduled dynamically over -j local
// processes or, under mpirun/srun, over the MPI ranks (rank 0 coordinates).
#pragma once
#include <atomic>
#include <string>
#include <vector>

#include "scene/loader.h"

namespace slidebeam::study {

struct StudyOptions {
  std::string scene;
  std::string outDir;
  std::vector<std::string> vary;    ///< NAME=SPEC or @FILE.csv (plan.h)
  std::vector<std::string> reduce;  ///< NAME=EXPR (reduction.h)
  Overrides sets;                   ///< --set for every run
  int jobs = 0;                     ///< local processes; 0: all cores
  std::string keep = "sensors";     ///< none, sensors or all
  bool resume = false;
  int samples = 0;
  unsigned long seed = 1;
  bool quiet = false;
  std::string command;  ///< the command line, recorded in study.json
  std::string program;  ///< the slidebeam executable that runs each scene
};

/// One row of study.csv.
struct RunRecord {
  long index = -1;
  std::string status;  ///< completed, failed or interrupted
  int exitCode = 0;
  std::string reason;
  std::vector<double> reductions;
  double solverSeconds = 0, wallSeconds = 0;
};

/// Runs the study; returns the program's exit code (0, 2 for bad input, 130 when
/// interrupted; failed runs do not fail the study).
int runStudy(const StudyOptions& opt, const std::atomic<bool>* stop);

/// Serialization of a record for MPI messages (and tests).
std::string encode(const RunRecord& r);
RunRecord decode(const std::string& s);

}  // namespace slidebeam::study
