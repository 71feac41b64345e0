// The linearized (eigen) analysis: modes of M q̈ + D q̇ + K q = 0 about the state the
// previous analysis left (a static equilibrium, the end of a dynamic run), or about the
// initial state when it comes first (docs/theory.md §T-12). Writes modes.csv, the mode
// shapes at the sensors (mode_sensors.csv) and a ParaView series per mode.
#pragma once
#include "solvers/analysis.h"
#include "solvers/eigen_solver.h"

namespace slidebeam {

struct EigenAnalysisOptions {
  EigenOptions eigen;
  /// Free coordinate rates at the state: as the state has them (a steady travelling
  /// state when the scene's initial rates describe one), or zero (at rest).
  enum class About { State, Rest } about = About::State;
  /// Make accelerations and multipliers consistent first (the dynamic start-up, theory
  /// §T-8.3); Model::addEigen sets it unless a dynamic run precedes.
  bool consistent = true;
  /// [m] largest displacement of a drawn point in the mode series; ≤ 0: 5 % of the
  /// model's extent.
  double amplitude = 0;
  int framesPerPeriod = 24;  ///< VTK frames of one period of a mode (0: no mode series)
};

class EigenAnalysis final : public Analysis {
 public:
  explicit EigenAnalysis(EigenAnalysisOptions opt = {}) : opt_(opt) {}
  std::string name() const override { return "eigen"; }
  /// Leaves s at the linearization state. Throws NumericalError, InputError.
  bool run(System& sys, State& s, Output& out, RunControl& rc) override;
  double endTime(double tStart) const override { return tStart; }
  const EigenAnalysisOptions& options() const { return opt_; }
  EigenAnalysisOptions& options() { return opt_; }
  /// The modes of the last run (empty before).
  const EigenResult& result() const { return result_; }

 private:
  EigenAnalysisOptions opt_;
  EigenResult result_;
};

}  // namespace slidebeam
