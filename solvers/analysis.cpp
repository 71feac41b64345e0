#include "solvers/analysis.h"

#include <chrono>

#include "core/errors.h"
#include "core/scene/loader.h"

namespace slidebeam {
namespace {
double seconds(std::chrono::steady_clock::time_point a) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - a).count();
}
}  // namespace

bool StaticAnalysis::run(Scene& scene, State& s, Output& out, RunControl& rc) {
  StaticSolver solver(*scene.system, opt_);
  const auto t0 = std::chrono::steady_clock::now();
  double outSeconds = 0;
  solver.solve(s, [&](const State& x, double factor) {
    const auto w = std::chrono::steady_clock::now();
    out.staticIncrement(x, factor >= 1.0 - 1e-12);
    outSeconds += seconds(w);
    if (rc.progress) rc.progress(factor, x.t);
  });
  rc.counters.solverSeconds += seconds(t0) - outSeconds;
  const StaticStats& st = solver.stats();
  rc.counters.loadSteps += st.loadSteps;
  rc.counters.newtonIterations += st.newton.iterations;
  rc.counters.jacobianUpdates += st.newton.jacobians;
  return true;
}

bool DynamicAnalysis::run(Scene& scene, State& s, Output& out, RunControl& rc) {
  TimeIntegrator ti(*scene.system, opt_);
  const auto t0 = std::chrono::steady_clock::now();
  ti.initialize(s);
  out.dynamicStart(s, tEnd_);
  const double tStart = s.t;
  double outSeconds = 0;
  bool complete = false;
  try {
    complete = ti.run(s, tEnd_, [&](const State& x) {
      const auto w = std::chrono::steady_clock::now();
      out.step(x);
      outSeconds += seconds(w);
      if (rc.progress) rc.progress((x.t - tStart) / (tEnd_ - tStart), x.t);
    }, rc.stop);
  } catch (...) {
    rc.counters.solverSeconds += seconds(t0) - outSeconds;
    const IntegratorStats& st = ti.stats();
    rc.counters.steps += st.steps;
    rc.counters.newtonIterations += st.newton.iterations;
    rc.counters.jacobianUpdates += st.newton.jacobians;
    throw;
  }
  rc.counters.solverSeconds += seconds(t0) - outSeconds;
  const IntegratorStats& st = ti.stats();
  rc.counters.steps += st.steps;
  rc.counters.halvings += st.halvings;
  rc.counters.newtonIterations += st.newton.iterations;
  rc.counters.jacobianUpdates += st.newton.jacobians;
  return complete;
}

namespace {

void newtonOptions(const Tag& t, NewtonOptions& n) {
  n.rtol = t.positive("tol", n.rtol);
  n.atol = t.positive("atol", n.rtol);
  n.maxIterations = t.integer("maxIterations", n.maxIterations, 1);
  if (n.maxIterations > 1000) t.fail("maxIterations", "at most 1000");
}

void staticTag(const Tag& t, SceneBuilder& b) {
  StaticOptions o;
  o.loadSteps = t.integer("loadSteps", 1, 1);
  if (o.loadSteps > 1000000) t.fail("loadSteps", "more than 1000000 load steps");
  o.maxBisections = t.integer("maxBisections", o.maxBisections, 0);
  if (o.maxBisections > 30) t.fail("maxBisections", "at most 30");
  newtonOptions(t, o.newton);
  o.linear = parseLinearSolverKind(t.choice("linearSolver", {"klu", "umfpack"}, "klu"));
  for (const auto& a : b.scene().analyses)
    if (a->kind() == "dynamic") t.fail("", "<static> must come before <dynamic>");
  b.scene().analyses.push_back(std::make_unique<StaticAnalysis>(o));
  t.noChildren();
}

void dynamicTag(const Tag& t, SceneBuilder& b) {
  IntegratorOptions o;
  const std::string scheme = t.choice("integrator", {"trapezoidal", "generalizedAlpha"}, "trapezoidal");
  o.scheme = scheme == "trapezoidal" ? IntegratorOptions::Scheme::Trapezoidal : IntegratorOptions::Scheme::GeneralizedAlpha;
  o.rhoInf = t.number("rhoInf", 0.9);
  if (o.rhoInf < 0 || o.rhoInf > 1) t.fail("rhoInf", "must be in [0, 1]");
  if (scheme == "trapezoidal" && t.has("rhoInf")) t.fail("rhoInf", "applies to integrator=\"generalizedAlpha\" only");
  o.dt = t.positive("dt");
  const double tStart = b.scene().analyses.empty() ? b.scene().t0 : b.scene().analyses.back()->endTime(b.scene().t0);
  const double tEnd = t.number("tEnd");
  if (!(tEnd > tStart)) t.fail("tEnd", "must be after the start time " + std::to_string(tStart));
  if ((tEnd - tStart) / o.dt > 1e8) t.fail("dt", "more than 1e8 steps");
  o.maxHalvings = t.integer("maxHalvings", 0, 0);
  if (o.maxHalvings > 20) t.fail("maxHalvings", "at most 20 (a step of dt/1e6)");
  o.newton.modified = t.choice("newton", {"modified", "full"}, "modified") == "modified";
  o.newton.refreshRate = t.positive("refreshRate", o.newton.refreshRate);
  newtonOptions(t, o.newton);
  o.linear = parseLinearSolverKind(t.choice("linearSolver", {"klu", "umfpack"}, "klu"));
  b.scene().analyses.push_back(std::make_unique<DynamicAnalysis>(o, tEnd));
  t.noChildren();
}

}  // namespace

void registerSolverTags(TagRegistry& r) {
  r.add("static", staticTag);
  r.add("dynamic", dynamicTag);
}

}  // namespace slidebeam
