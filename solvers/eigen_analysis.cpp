#include "solvers/eigen_analysis.h"

#include <algorithm>
#include <chrono>
#include <cmath>

#include "output/csv_writer.h"
#include "output/drawing.h"
#include "output/vtk_series_writer.h"
#include "solvers/time_integrator.h"

namespace slidebeam {
namespace {

using Complex = std::complex<double>;

// z0 + Re(c · shape) on the free coordinates.
State displaced(const State& s0, const Eigen::VectorXcd& shape, Complex c) {
  State s = s0;
  for (int i = 0; i < shape.size(); ++i) s.z[i] += (c * shape[i]).real();
  return s;
}

double largestPointMove(const Drawing& a, const Drawing& b) {
  double m = 0;
  for (int i = 0; i < std::min(a.numPoints(), b.numPoints()); ++i)
    m = std::max(m, std::hypot(a.x()[i] - b.x()[i], a.y()[i] - b.y()[i]));
  return m;
}

double extent(const Drawing& d) {
  if (d.numPoints() == 0) return 1.0;
  const auto [x0, x1] = std::minmax_element(d.x().begin(), d.x().end());
  const auto [y0, y1] = std::minmax_element(d.y().begin(), d.y().end());
  return std::max(std::hypot(*x1 - *x0, *y1 - *y0), 1e-12);
}

// One period of the mode as frames, scaled so that the largest drawn point moves by
// `amplitude` [m] (theory §T-12.4). An oscillating mode is drawn at the phases of
// e^{iωt}; a real mode (divergence, a rigid-body drift) grows from 0 to its amplitude.
void writeModeSeries(const System& sys, const State& s0, const EigenMode& m, int k, const Output& out, double amplitude,
                     int frames) {
  Drawing ref;
  drawSystem(sys, s0.eval(), ref);
  const double eps = 1e-6 * extent(ref);
  double move = 0;
  for (Complex c : {Complex(1, 0), Complex(0, -1)}) {
    Drawing d;
    drawSystem(sys, displaced(s0, m.shape, eps * c).eval(), d);
    move = std::max(move, largestPointMove(ref, d) / eps);
  }
  if (!(move > 0)) return;  // the mode moves nothing that is drawn (a multiplier-only mode)
  const double a = (amplitude > 0 ? amplitude : 0.05 * extent(ref)) / move;
  const double w = std::abs(m.lambda.imag());
  const double period = w > 0 ? 2 * M_PI / w : 1.0;
  VtkSeriesWriter vtk(out.options().dir, out.options().stem + "_mode" + std::to_string(k));
  for (int j = 0; j <= frames; ++j) {
    const double t = period * j / frames;
    const Complex c = w > 0 ? a * std::exp(Complex(0, w * t)) : Complex(a * j / frames, 0);
    Drawing d;
    drawSystem(sys, displaced(s0, m.shape, c).eval(), d);
    vtk.write(t, d);
  }
  vtk.flush();
}

// modes.csv: one row per mode (docs/scene-format.md "<eigen>").
void writeModes(const EigenResult& r, const std::string& path) {
  CsvWriter csv(path, {"real", "imag", "omega", "frequency", "damping_ratio", "stable", "residual"}, "mode");
  double scale = 0;
  for (const auto& m : r.modes) scale = std::max(scale, std::abs(m.lambda));
  for (std::size_t k = 0; k < r.modes.size(); ++k) {
    const Complex l = r.modes[k].lambda + Complex(0.0, 0.0);  // no "-0" in the file
    const double w = std::abs(l.imag());
    csv.row(static_cast<double>(k + 1), {l.real(), l.imag(), w, w / (2 * M_PI), dampingRatio(l) + 0.0,
                                         isStable(l, scale) ? 1.0 : 0.0, r.modes[k].residual});
  }
}

// mode_sensors.csv: each sensor component's derivative along the real and imaginary
// parts of the shape (central differences; sensors reading reactions or energies are
// not linearized: they need the residual of a perturbed state that is no state).
void writeModeSensors(const System& sys, const State& s0, const EigenResult& r, const Output& out,
                      const std::string& path) {
  std::vector<const Sensor*> used;
  std::vector<std::string> cols;
  for (const auto& sn : out.sensors()) {
    if (sn->needsResidual() || sn->needsEnergy()) continue;
    used.push_back(sn.get());
    for (const auto& c : sn->components()) {
      cols.push_back(sn->name() + "." + c + ".re");
      cols.push_back(sn->name() + "." + c + ".im");
    }
  }
  if (used.empty()) return;
  CsvWriter csv(path, cols, "mode");
  const double eps = 1e-6;
  auto read = [&](const State& s) {
    std::vector<double> v;
    SensorContext c{sys, s};
    for (const Sensor* sn : used) sn->evaluate(c, v);
    return v;
  };
  for (std::size_t k = 0; k < r.modes.size(); ++k) {
    const auto& m = r.modes[k];
    const std::vector<double> pr = read(displaced(s0, m.shape, eps)), mr = read(displaced(s0, m.shape, -eps));
    const std::vector<double> pi = read(displaced(s0, m.shape, Complex(0, -eps)));
    const std::vector<double> mi = read(displaced(s0, m.shape, Complex(0, eps)));
    std::vector<double> row;
    for (std::size_t i = 0; i < pr.size(); ++i) {
      row.push_back((pr[i] - mr[i]) / (2 * eps));
      row.push_back((pi[i] - mi[i]) / (2 * eps));
    }
    csv.row(static_cast<double>(k + 1), row);
  }
}

}  // namespace

bool EigenAnalysis::run(System& sys, State& s, Output& out, RunControl& rc) {
  const auto t0 = std::chrono::steady_clock::now();
  if (opt_.about == EigenAnalysisOptions::About::Rest) s.zd.head(sys.dofs().nFree()).setZero();
  if (opt_.consistent) {
    makeVelocitiesConsistent(sys, s);
    solveInitialAccelerations(sys, s, opt_.eigen.linear);
  }
  try {
    result_ = solveModes(linearize(sys, s), opt_.eigen);
  } catch (const NumericalError& e) {
    if (std::isnan(e.time())) throw NumericalError(e.what(), s.t);  // the time of the state
    throw;
  }
  rc.counters.solverSeconds += std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  // The eigensolver cannot be interrupted inside; a signal that came meanwhile ends the
  // analysis before anything is written (no table without its modes), or between the
  // series of two modes (the tables are complete, the series written so far are whole).
  auto stopped = [&] { return rc.stop && rc.stop->load(); };
  if (stopped()) return false;
  out.referenceState(s);
  if (!out.options().dir.empty()) {
    writeModes(result_, out.options().dir + "/modes.csv");
    writeModeSensors(sys, s, result_, out, out.options().dir + "/mode_sensors.csv");
    if (out.options().vtk && opt_.framesPerPeriod > 0)
      for (std::size_t k = 0; k < result_.modes.size(); ++k) {
        if (stopped()) return false;
        writeModeSeries(sys, s, result_.modes[k], static_cast<int>(k + 1), out, opt_.amplitude, opt_.framesPerPeriod);
      }
  }
  if (rc.progress) rc.progress(1.0, s.t);
  return true;
}

}  // namespace slidebeam
