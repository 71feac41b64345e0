// Scene tags of analyses: <static> and <dynamic>, with their Newton and linear-solver
// options.
#include "scene/tag_families.h"

#include <algorithm>
#include <cmath>

#include "core/errors.h"
#include "output/sensor.h"
#include "scene/attributes.h"
#include "solvers/analysis.h"

namespace slidebeam {
namespace {

void newtonOptions(const Tag& t, NewtonOptions& n) {
  n.rtol = t.positive("tol", n.rtol);
  n.atol = t.positive("atol", n.rtol);
  n.maxIterations = t.integer("maxIterations", n.maxIterations, 1);
  if (n.maxIterations > 1000) t.fail("maxIterations", "at most 1000");
}

// A sensor component ("load_point.u2") as a scalar of the state, for displacement
// control and stop criteria. The sensor must be defined before the analysis.
PathProbe probeOf(const Tag& t, const std::string& attr, SceneBuilder& b) {
  const std::string full = t.str(attr);
  const auto dot = full.rfind('.');
  if (dot == std::string::npos || dot == 0 || dot + 1 == full.size())
    t.fail(attr, "expected SENSOR.COMPONENT, for example load_point.u2");
  const std::string name = full.substr(0, dot), comp = full.substr(dot + 1);
  const Sensor* sensor = nullptr;
  std::vector<std::string> names;
  for (const auto& s : b.model().sensors()) {
    names.push_back(s->name());
    if (s->name() == name) sensor = s.get();
  }
  if (!sensor) {
    const std::string near = nearestName(name, names);
    t.fail(attr, "no sensor '" + name + "' is defined before this point" +
                     (near.empty() ? "" : "; did you mean '" + near + "'?"));
  }
  if (sensor->needsEnergy()) t.fail(attr, "an energy sensor cannot control or stop a path");
  const std::vector<std::string> comps = sensor->components();
  const auto it = std::find(comps.begin(), comps.end(), comp);
  if (it == comps.end()) {
    std::string list;
    for (const auto& c : comps) list += (list.empty() ? "" : ", ") + c;
    t.fail(attr, "sensor '" + name + "' has no component '" + comp + "' (it has " + list + ")");
  }
  const std::size_t k = static_cast<std::size_t>(it - comps.begin());
  const System* sys = &b.system();
  return {full, [sensor, sys, k](const State& s) {
            Eigen::VectorXd r;
            if (sensor->needsResidual()) sys->residual(s.eval(), r);
            std::vector<double> v;
            sensor->evaluate(SensorContext{*sys, s, sensor->needsResidual() ? &r : nullptr}, v);
            return v.at(k);
          }};
}

// <static control="displacement|arcLength" ...>: path following (docs/scene-format.md).
void pathTag(const Tag& t, SceneBuilder& b, const std::string& control) {
  PathOptions o;
  o.method = control == "displacement" ? PathOptions::Method::Displacement : PathOptions::Method::ArcLength;
  if (o.method == PathOptions::Method::Displacement) {
    o.control = probeOf(t, "controlSensor", b);
  } else {
    if (t.has("controlSensor")) t.fail("controlSensor", "applies to control=\"displacement\"");
    o.spherical = t.choice("constraint", {"cylindrical", "spherical"}, "cylindrical") == "spherical";
    o.psi = t.positive("psi", o.psi);
    if (!o.spherical && t.has("psi")) t.fail("psi", "applies to constraint=\"spherical\"");
  }
  o.firstStep = t.number("step", o.firstStep);
  if (o.firstStep == 0) t.fail("step", "must be non-zero (its sign gives the direction)");
  o.desiredIterations = t.integer("desiredIterations", o.desiredIterations, 1);
  o.maxIncrements = t.integer("maxIncrements", o.maxIncrements, 1);
  if (o.maxIncrements > 10000000) t.fail("maxIncrements", "at most 1e7");
  o.minStepRatio = t.positive("minStep", o.minStepRatio);
  o.maxStepRatio = t.positive("maxStep", o.maxStepRatio);
  if (o.minStepRatio > 1) t.fail("minStep", "is relative to the first step: at most 1");
  if (o.maxStepRatio < 1) t.fail("maxStep", "is relative to the first step: at least 1");
  o.lambdaMax = t.number("lambdaMax", o.lambdaMax);
  o.lambdaMin = t.number("lambdaMin", o.lambdaMin);
  if (!(o.lambdaMin < o.lambdaMax)) t.fail("lambdaMin", "must be below lambdaMax");
  o.maxPathLength = t.positive("maxPathLength", o.maxPathLength);
  if (t.has("stopSensor")) {
    o.stopProbe = probeOf(t, "stopSensor", b);
    o.stopValue = t.number("stopValue");
  } else if (t.has("stopValue")) {
    t.fail("stopValue", "needs stopSensor");
  }
  if (!std::isfinite(o.lambdaMax) && !std::isfinite(o.lambdaMin) && !o.stopProbe && !t.has("maxIncrements") &&
      !t.has("maxPathLength"))
    t.fail("control",
           "path following needs a stop criterion: lambdaMax, lambdaMin, stopSensor with stopValue, "
           "maxPathLength or maxIncrements");
  o.detectCritical = t.flag("detect", true);
  newtonOptions(t, o.newton);
  o.linear = parseLinearSolverKind(t.choice("linearSolver", {"auto", "klu", "umfpack", "banded"}, "auto"));
  b.model().addAnalysis(std::make_unique<PathFollowingAnalysis>(o));
}

void staticTag(const Tag& t, SceneBuilder& b) {
  for (const auto& a : b.model().analyses())
    if (a->name() == "dynamic") t.fail("", "<static> must come before <dynamic>");
  const std::string control = t.choice("control", {"load", "displacement", "arcLength"}, "load");
  if (control != "load") return pathTag(t, b, control);
  StaticOptions o;
  o.loadSteps = t.integer("loadSteps", 1, 1);
  if (o.loadSteps > 1000000) t.fail("loadSteps", "more than 1000000 load steps");
  o.maxBisections = t.integer("maxBisections", o.maxBisections, 0);
  if (o.maxBisections > 30) t.fail("maxBisections", "at most 30");
  newtonOptions(t, o.newton);
  o.linear = parseLinearSolverKind(t.choice("linearSolver", {"auto", "klu", "umfpack", "banded"}, "auto"));
  for (const auto& a : b.model().analyses())
    if (a->name() == "dynamic") t.fail("", "<static> must come before <dynamic>");
  b.model().addStatic(o);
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
  o.newton.matrixCost = t.number("matrixCost", o.newton.matrixCost);
  if (!(o.newton.matrixCost >= 0) || o.newton.matrixCost > 1e9)
    t.fail("matrixCost", "must be a number of residuals and solves in [0, 1e9] (0: off)");
  newtonOptions(t, o.newton);
  o.linear = parseLinearSolverKind(t.choice("linearSolver", {"auto", "klu", "umfpack", "banded"}, "auto"));
  b.model().addDynamic(o, tEnd);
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
  o.eigen.linear = parseLinearSolverKind(t.choice("linearSolver", {"auto", "klu", "umfpack", "banded"}, "auto"));
  o.about = t.choice("about", {"state", "rest"}, "state") == "rest" ? EigenAnalysisOptions::About::Rest
                                                                    : EigenAnalysisOptions::About::State;
  o.amplitude = t.number("amplitude", 0.0);
  if (o.amplitude < 0) t.fail("amplitude", "must be >= 0 [m] (0: 5 % of the model's extent)");
  o.framesPerPeriod = t.integer("frames", o.framesPerPeriod, 0);
  if (o.framesPerPeriod > 1000) t.fail("frames", "at most 1000");
  b.model().addEigen(o);
}

}  // namespace

void registerAnalysisTags(TagRegistry& r) {
  r.add("static", staticTag);
  r.add("dynamic", dynamicTag);
  r.add("eigen", eigenTag);
}

}  // namespace slidebeam
