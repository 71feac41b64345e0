#include "output/output.h"

#include <cmath>
#include <limits>

#include "core/system.h"
#include "output/drawing.h"

namespace slidebeam {

std::vector<std::string> sensorColumns(const std::vector<std::unique_ptr<Sensor>>& sensors) {
  std::vector<std::string> c;
  for (const auto& s : sensors)
    for (const auto& comp : s->components()) c.push_back(s->name() + "." + comp);
  return c;
}

namespace {

std::vector<std::string> columns(const std::vector<std::unique_ptr<Sensor>>& sensors, bool loadFactor) {
  std::vector<std::string> c = sensorColumns(sensors);
  if (loadFactor) c.insert(c.begin(), "lambda");
  return c;
}

}  // namespace

Output::Output(const System& sys, const std::vector<std::unique_ptr<Sensor>>& sensors, OutputOptions opt)
    : sys_(sys), sensors_(sensors), opt_(std::move(opt)), table_(columns(sensors, opt_.loadFactorColumn)) {
  if (!opt_.dir.empty()) {
    csv_ = std::make_unique<CsvWriter>(opt_.dir + "/sensors.csv", table_.columns());
    if (opt_.vtk) vtk_ = std::make_unique<VtkSeriesWriter>(opt_.dir, opt_.stem);
  }
  for (const auto& s : sensors) {
    needResidual_ = needResidual_ || s->needsResidual();
    needEnergy_ = needEnergy_ || s->needsEnergy();
  }
}

void Output::writeRow(const State& s) {
  std::vector<double> v;
  // The energy account has just evaluated the residual at this state: reuse it.
  Eigen::VectorXd r;
  const Eigen::VectorXd* res = nullptr;
  if (needResidual_ && needEnergy_) {
    res = &energy_.residual();
  } else if (needResidual_) {
    sys_.residual(s.eval(), r);
    res = &r;
  }
  SensorContext c{sys_, s, res, needEnergy_ ? &energy_ : nullptr};
  if (opt_.loadFactorColumn) v.push_back(s.loadFactor);
  for (const auto& sn : sensors_) sn->evaluate(c, v);
  if (csv_) csv_->row(s.t, v);
  if (opt_.keepTable) table_.addRow(s.t, v);
  ++rows_;
  lastRowT_ = s.t;
  haveRow_ = true;
}

void Output::writeFrame(const State& s) {
  if (!vtk_) return;
  Drawing d;
  drawSystem(sys_, s.eval(), d);
  vtk_->write(s.t, d);
  lastFrameT_ = s.t;
}

void Output::staticIncrement(const State& s, bool final) {
  if (!final && !opt_.allLoadSteps) return;
  if (needEnergy_) energy_.start(sys_, s);
  writeRow(s);
  writeFrame(s);
}

void Output::dynamicStart(const State& s, double tEnd) {
  vtkEvery_ = opt_.vtkEvery < 0 ? (tEnd - s.t) / 20.0 : opt_.vtkEvery;
  t0_ = s.t;
  rowCount_ = frameCount_ = 1;
  referenceState(s);
}

void Output::referenceState(const State& s) {
  if (needEnergy_) energy_.start(sys_, s);
  if (!(haveRow_ && lastRowT_ == s.t)) writeRow(s);
  if (lastFrameT_ != s.t) writeFrame(s);
}

namespace {

// Output times are t0 + k·every, k = 1, 2, ...: a row is due at t when t has reached the
// k-th time (to 1e-9 relative). The count k jumps to the first time after t, computed
// rather than stepped, so that any interval (1e-300 too) costs O(1) per step.
bool due(double t, double t0, double every, long& k) {
  if (every <= 0) return true;
  const double eps = 1e-9 * std::max(1.0, std::abs(t));
  if (t < t0 + static_cast<double>(k) * every - eps) return false;
  const double next = std::floor((t + eps - t0) / every) + 1;
  k = next < 9e18 ? std::max(k + 1, static_cast<long>(next)) : std::numeric_limits<long>::max();
  return true;
}

}  // namespace

void Output::step(const State& s) {
  const bool row = due(s.t, t0_, opt_.sensorEvery, rowCount_);
  if (needEnergy_) energy_.update(sys_, s, row);  // energies only for the rows written
  if (row) writeRow(s);
  if (due(s.t, t0_, vtkEvery_, frameCount_)) writeFrame(s);
}

void Output::substep(const State& s) {
  if (needEnergy_) energy_.update(sys_, s, false);
}

void Output::pathIncrement(const State& s, int k) {
  if (needEnergy_) energy_.start(sys_, s);
  writeRow(s);
  if (!vtk_) return;
  if (!pathVtk_) pathVtk_ = std::make_unique<VtkSeriesWriter>(opt_.dir, opt_.stem + "_path");
  Drawing d;
  drawSystem(sys_, s.eval(), d);
  pathVtk_->write(static_cast<double>(k), d);
}

void Output::topologyEvent(const State& s, double dE) {
  if (needEnergy_) energy_.event(sys_, s, dE);
}

void Output::finish(const State& s) {
  if (lastFrameT_ != s.t && s.z.allFinite()) writeFrame(s);
  if (vtk_) vtk_->flush();
  if (pathVtk_) pathVtk_->flush();
}

}  // namespace slidebeam
