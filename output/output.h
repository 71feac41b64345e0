// Writes what a run produces: sensors.csv rows and VTK frames at the requested times,
// and keeps the energy account when a sensor needs it. Solvers report accepted states;
// the output decides what to write (README, "Running a scene", and docs/scene-format.md).
#pragma once
#include <memory>
#include <string>
#include <vector>

#include "output/csv_writer.h"
#include "output/energy_account.h"
#include "output/reaction_filter.h"
#include "output/sensor.h"
#include "output/sensor_table.h"
#include "output/vtk_series_writer.h"

namespace slidebeam {

class System;

struct OutputOptions {
  std::string dir;             ///< output directory (must exist and be writable); "" writes no files
  std::string stem = "scene";  ///< .pvd name
  double sensorEvery = 0;      ///< [s]; 0 writes every step
  double vtkEvery = -1;        ///< [s]; < 0: 20 frames per dynamic run; 0: every step
  bool vtk = true;
  bool allLoadSteps = false;      ///< write every static load increment (same t)
  bool keepTable = true;          ///< keep the rows in memory too (table())
  bool loadFactorColumn = false;  ///< a column `lambda` (the state's load factor) after `t`
  /// Report constraint forces filtered in time where the scheme leaves parasitic modes
  /// undamped (output/reaction_filter.h, docs/theory.md (T-33a)); false writes them raw.
  bool filterReactions = true;
};

class Output {
 public:
  Output(const System& sys, const std::vector<std::unique_ptr<Sensor>>& sensors, OutputOptions opt);
  /// A converged static load increment (final = the last one).
  void staticIncrement(const State& s, bool final);
  /// The start of a dynamic run over [s.t, tEnd]; writes s unless it was just written.
  /// `undampedModes`: the time scheme leaves the parasitic modes of the constraint forces
  /// undamped (spectral radius 1 at ωh → ∞), so that they are reported filtered (T-33a).
  void dynamicStart(const State& s, double tEnd, bool undampedModes = false);
  /// A state the run reports as it is (the start of a dynamic run, the state an eigen
  /// analysis linearizes about): a row and a frame unless this time was just written.
  void referenceState(const State& s);
  /// Converged increment k (0: the start) of a path-following statics: a row, and a
  /// frame of the series `<stem>_path.pvd` whose time is k (ParaView then plays the
  /// path; the load factor is in sensors.csv and in no time axis, since it turns back).
  void pathIncrement(const State& s, int k);
  /// An accepted time step.
  void step(const State& s);
  /// A state inside a nominal step (after a step halving): the work integrals take it in;
  /// nothing is written.
  void substep(const State& s);
  /// A topology event at s (after it) changed kinetic + strain energy by dE [J]: the
  /// energy account books it as its own channel and restarts its work increments.
  void topologyEvent(const State& s, double dE);
  /// Writes a last VTK frame if the last state was not written (interrupted runs too).
  void finish(const State& s);

  const OutputOptions& options() const { return opt_; }
  const std::vector<std::unique_ptr<Sensor>>& sensors() const { return sensors_; }
  std::string csvPath() const { return csv_ ? csv_->path() : std::string(); }
  std::string pvdPath() const { return vtk_ ? vtk_->pvdPath() : std::string(); }
  long rows() const { return rows_; }
  /// The rows written so far (when OutputOptions::keepTable).
  const SensorTable& table() const { return table_; }
  int frames() const { return vtk_ ? vtk_->frames() : 0; }
  const EnergyAccount& energy() const { return energy_; }

 private:
  /// A row at s; `dynamic`: s is a state of a time integration, whose constraint forces
  /// enter the filter's history and are written filtered.
  void writeRow(const State& s, bool dynamic = false);
  /// The constraint-force columns of the sensors at s into the filter's history, from
  /// `row` when it holds every column at s, else evaluated (only those sensors).
  void recordReactions(const State& s, const std::vector<double>* row);
  /// Whether a row may be due within the filter's reach of s (the states before a row
  /// must be recorded).
  bool rowSoon(const State& s) const;
  /// What sensors read at s; the residual (into r, unless the energy account holds it)
  /// only when `residual`.
  SensorContext context(const State& s, Eigen::VectorXd& r, bool residual) const;
  void writeFrame(const State& s);
  const System& sys_;
  const std::vector<std::unique_ptr<Sensor>>& sensors_;
  OutputOptions opt_;
  std::unique_ptr<CsvWriter> csv_;
  SensorTable table_;
  long rows_ = 0;
  std::unique_ptr<VtkSeriesWriter> vtk_, pathVtk_;
  EnergyAccount energy_;
  bool needResidual_ = false, needEnergy_ = false;
  double lastRowT_ = -1e300, lastFrameT_ = -1e300, t0_ = 0, vtkEvery_ = 0;
  long rowCount_ = 1, frameCount_ = 1;  // the next output time is t0 + count·every
  bool haveRow_ = false;
  // (T-33a): the row ranges [first, first + count) of constraint-force columns, the
  // filter of their values, whether it is on (a dynamic run whose scheme leaves the modes
  // undamped), and the time of the last state recorded.
  std::vector<std::pair<int, int>> reactionColumns_;
  ReactionFilter filter_;
  bool filterOn_ = false, reactionsNeedResidual_ = false;
  double lastStateT_ = 0;
  std::vector<double> raw_;
};

/// Column names `<sensor>.<component>` of all sensors (without `t`).
std::vector<std::string> sensorColumns(const std::vector<std::unique_ptr<Sensor>>& sensors);

}  // namespace slidebeam
