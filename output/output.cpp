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
  int column = opt_.loadFactorColumn ? 1 : 0;
  for (const auto& s : sensors) {
    needResidual_ = needResidual_ || s->needsResidual();
    needEnergy_ = needEnergy_ || s->needsEnergy();
    const int n = static_cast<int>(s->components().size());
    if (s->reportsConstraintForces() && n > 0) {
      reactionColumns_.push_back({column, n});
      reactionsNeedResidual_ = reactionsNeedResidual_ || s->needsResidual();
    }
    column += n;
  }
}

SensorContext Output::context(const State& s, Eigen::VectorXd& r, bool residual) const {
  // The energy account has just evaluated the residual at this state: reuse it.
  const Eigen::VectorXd* res = nullptr;
  if (residual && needEnergy_) {
    res = &energy_.residual();
  } else if (residual) {
    sys_.residual(s.eval(), r);
    res = &r;
  }
  return SensorContext{sys_, s, res, needEnergy_ ? &energy_ : nullptr};
}

void Output::writeRow(const State& s, bool dynamic) {
  std::vector<double> v;
  Eigen::VectorXd r;
  const SensorContext c = context(s, r, needResidual_);
  if (opt_.loadFactorColumn) v.push_back(s.loadFactor);
  for (const auto& sn : sensors_) sn->evaluate(c, v);
  if (dynamic && filterOn_) {
    recordReactions(s, &v);
    if (filter_.filtered(raw_)) {
      std::size_t i = 0;
      for (const auto& [first, count] : reactionColumns_)
        for (int j = 0; j < count; ++j) v[first + j] = raw_[i++];
    }
  }
  if (csv_) csv_->row(s.t, v);
  if (opt_.keepTable) table_.addRow(s.t, v);
  ++rows_;
  lastRowT_ = s.t;
  haveRow_ = true;
}

void Output::recordReactions(const State& s, const std::vector<double>* row) {
  raw_.clear();
  if (row) {
    for (const auto& [first, count] : reactionColumns_)
      raw_.insert(raw_.end(), row->begin() + first, row->begin() + first + count);
  } else {
    // Only the constraint-force sensors, in the order of their columns.
    Eigen::VectorXd r;
    const SensorContext c = context(s, r, reactionsNeedResidual_);
    for (const auto& sn : sensors_)
      if (sn->reportsConstraintForces()) sn->evaluate(c, raw_);
  }
  filter_.record(s.t, raw_);
  lastStateT_ = s.t;
}

bool Output::rowSoon(const State& s) const {
  // The next row is due at t0 + k·every (rowCount_ = k); the filter needs the
  // ReactionFilter::kPoints − 1 states before it, at about the last step's size apart.
  if (opt_.sensorEvery <= 0) return true;
  const double h = s.t - lastStateT_, next = t0_ + static_cast<double>(rowCount_) * opt_.sensorEvery;
  return !(h > 0) || next - s.t <= (ReactionFilter::kPoints - 0.5) * h;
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

void Output::dynamicStart(const State& s, double tEnd, bool undampedModes) {
  vtkEvery_ = opt_.vtkEvery < 0 ? (tEnd - s.t) / 20.0 : opt_.vtkEvery;
  t0_ = s.t;
  rowCount_ = frameCount_ = 1;
  // The start is consistent (§T-8.3): free of the modes, the first state of the history.
  filterOn_ = opt_.filterReactions && undampedModes && !reactionColumns_.empty();
  filter_.clear();
  referenceState(s);
  if (filterOn_) recordReactions(s, nullptr);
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
  if (row) {
    writeRow(s, true);
  } else if (filterOn_) {
    // The states before a row are its filter's history (T-33a); far from one, skipped.
    if (rowSoon(s)) {
      recordReactions(s, nullptr);
    } else {
      filter_.clear();
      lastStateT_ = s.t;
    }
  }
  if (due(s.t, t0_, vtkEvery_, frameCount_)) writeFrame(s);
}

void Output::substep(const State& s) {
  if (needEnergy_) energy_.update(sys_, s, false);
  if (filterOn_) recordReactions(s, nullptr);  // a state of the history like any step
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
  // The restart (§T-14.5) sets rates and accelerations anew from a state projected onto
  // the constraints (T-34a), (T-34b): it ends the modes of the states before, so the
  // history starts again at it.
  if (filterOn_) {
    filter_.clear();
    recordReactions(s, nullptr);
  }
}

void Output::finish(const State& s) {
  if (lastFrameT_ != s.t && s.z.allFinite()) writeFrame(s);
  if (vtk_) vtk_->flush();
  if (pathVtk_) pathVtk_->flush();
}

}  // namespace slidebeam
