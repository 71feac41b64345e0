// Scene tags of analyses: <static> and <dynamic>, with their Newton and linear-solver
// options.
#include "scene/tag_families.h"

#include "core/errors.h"
#include "solvers/analysis.h"

namespace slidebeam {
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
  for (const auto& a : b.model().analyses())
    if (a->name() == "dynamic") t.fail("", "<static> must come before <dynamic>");
  b.model().addStatic(o);
  t.noChildren();
}

void dynamicTag(const Tag& t, SceneBuilder& b) {
  IntegratorOptions o;
  const std::string scheme = t.choice("integrator", {"trapezoidal", "generalizedAlpha"}, "trapezoidal");
  o.scheme =
      scheme == "trapezoidal" ? IntegratorOptions::Scheme::Trapezoidal : IntegratorOptions::Scheme::GeneralizedAlpha;
  o.rhoInf = t.number("rhoInf", 0.9);
  if (o.rhoInf < 0 || o.rhoInf > 1) t.fail("rhoInf", "must be in [0, 1]");
  if (scheme == "trapezoidal" && t.has("rhoInf")) t.fail("rhoInf", "applies to integrator=\"generalizedAlpha\" only");
  o.dt = t.positive("dt");
  const double tStart = b.model().endTime();
  const double tEnd = t.number("tEnd");
  if (!(tEnd > tStart)) t.fail("tEnd", "must be after the start time " + exactNumber(tStart));
  if ((tEnd - tStart) / o.dt > 1e8) t.fail("dt", "more than 1e8 steps");
  o.maxHalvings = t.integer("maxHalvings", 0, 0);
  if (o.maxHalvings > 20) t.fail("maxHalvings", "at most 20 (a step of dt/1e6)");
  o.newton.modified = t.choice("newton", {"modified", "full"}, "modified") == "modified";
  o.newton.refreshRate = t.positive("refreshRate", o.newton.refreshRate);
  newtonOptions(t, o.newton);
  o.linear = parseLinearSolverKind(t.choice("linearSolver", {"klu", "umfpack"}, "klu"));
  b.model().addDynamic(o, tEnd);
  t.noChildren();
}

void eigenTag(const Tag& t, SceneBuilder& b) {
  EigenAnalysisOptions o;
  o.eigen.modes = t.integer("modes", 10, 1);
  if (o.eigen.modes > 10000) t.fail("modes", "at most 10000");
  o.eigen.shift = t.number("shift", 0.0);
  if (t.has("frequency")) {
    o.eigen.frequency = t.number("frequency");
    if (!(o.eigen.frequency >= 0)) t.fail("frequency", "must be >= 0 [Hz]");
    if (t.has("shift")) t.fail("frequency", "give either shift or frequency");
  }
  const std::string method = t.choice("method", {"auto", "quadratic", "dense"}, "auto");
  o.eigen.method = method == "auto"        ? EigenOptions::Method::Auto
                   : method == "quadratic" ? EigenOptions::Method::Quadratic
                                           : EigenOptions::Method::Dense;
  o.eigen.tol = t.positive("tol", o.eigen.tol);
  if (o.eigen.tol >= 1e-2) t.fail("tol", "must be below 1e-2");
  o.eigen.maxRestarts = t.integer("maxRestarts", o.eigen.maxRestarts, 1);
  o.eigen.linear = parseLinearSolverKind(t.choice("linearSolver", {"klu", "umfpack"}, "klu"));
  o.about = t.choice("about", {"state", "rest"}, "state") == "rest" ? EigenAnalysisOptions::About::Rest
                                                                    : EigenAnalysisOptions::About::State;
  o.amplitude = t.number("amplitude", 0.0);
  if (o.amplitude < 0) t.fail("amplitude", "must be >= 0 [m] (0: 5 % of the model's extent)");
  o.framesPerPeriod = t.integer("frames", o.framesPerPeriod, 0);
  if (o.framesPerPeriod > 1000) t.fail("frames", "at most 1000");
  b.model().addEigen(o);
  t.noChildren();
}

}  // namespace

void registerAnalysisTags(TagRegistry& r) {
  r.add("static", staticTag);
  r.add("dynamic", dynamicTag);
  r.add("eigen", eigenTag);
}

}  // namespace slidebeam
