// The pieces of a study shared by the local and the MPI scheduler (study.cpp,
// study_mpi.cpp): the prepared study and the execution of one run.
#pragma once
#include <sys/types.h>

#include <map>

#include "apps/study/plan.h"
#include "apps/study/reduction.h"
#include "apps/study/study.h"

namespace slidebeam::study {

class PreparedStudy {
 public:
  /// Checks everything before any run starts (scene loads with the first parameter set,
  /// reductions against its columns, --out usable); throws InputError.
  explicit PreparedStudy(const StudyOptions& opt);
  const StudyOptions& options() const { return opt_; }
  const Plan& plan() const { return plan_; }
  long runs() const { return static_cast<long>(plan_.values.size()); }
  /// Indices still to run (all, or those not in study.csv when resuming).
  const std::vector<long>& pending() const { return pending_; }

  /// Starts run i as a child process; returns its pid.
  pid_t launch(long i) const;
  /// Reads the results of run i after its process ended with `status` (waitpid's).
  RunRecord collect(long i, int status, double wallSeconds) const;
  /// Records a finished run; study.csv is rewritten (atomically) at most every
  /// `interval` seconds and by flush().
  void record(const RunRecord& r, double interval = 0.5);
  void flush();
  long completed() const { return static_cast<long>(records_.size()); }

 private:
  void writeStudyJson() const;
  void loadPrevious();
  std::string runDir(long i) const;
  StudyOptions opt_;
  Plan plan_;
  std::vector<Reduction> reductions_;
  std::string sceneHash_;
  std::vector<long> pending_;
  std::map<long, std::string> previousRows_;  // resumed rows, kept as written
  std::map<long, RunRecord> records_;
  double lastWrite_ = -1e300;
};

/// True when this process runs under an MPI launcher with more than one rank (and the
/// program was built with MPI). The MPI scheduler, or nullptr-like false without MPI.
bool underMpi();
/// This process's rank as the launcher announces it (0 without MPI): only rank 0
/// writes study.json and study.csv.
int launcherRank();
int runStudyMpi(PreparedStudy& s, const std::atomic<bool>* stop);

}  // namespace slidebeam::study
