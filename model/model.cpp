#include "model/model.h"

#include <cmath>
#include <sstream>

#include "core/errors.h"

namespace slidebeam {

void RunResult::throwIfFailed() const {
  if (status != RunStatus::Failed) return;
  if (failure == FailureKind::Input) throw InputError(reason);
  throw NumericalError(reason, failureTime);
}

Model::Model() : system_(std::make_unique<System>()) {}

int Model::addGravity(std::array<double, 2> g, TimeFunctionPtr scale, const std::string& name) {
  std::vector<const Component*> targets;
  for (const auto& c : system_->components()) targets.push_back(c.get());
  int n = 0;
  for (const Component* c : targets)
    if (auto w = c->weight(name + ":" + c->name(), g, scale)) {
      system_->add(std::move(w));
      ++n;
    }
  return n;
}

void Model::addSensor(std::unique_ptr<Sensor> s) {
  require(s != nullptr, "Model::addSensor: null sensor");
  for (const auto& o : sensors_)
    if (o->name() == s->name()) throw InputError("another sensor is already named '" + s->name() + "'");
  sensors_.push_back(std::move(s));
}

double Model::endTime() const {
  double t = t0_;
  for (const auto& a : analyses_) t = a->endTime(t);
  return t;
}

StaticAnalysis& Model::addStatic(StaticOptions o) {
  for (const auto& a : analyses_)
    if (a->name() == "dynamic") throw InputError("a static analysis must come before the dynamic one");
  auto a = std::make_unique<StaticAnalysis>(o);
  StaticAnalysis& ref = *a;
  analyses_.push_back(std::move(a));
  return ref;
}

DynamicAnalysis& Model::addDynamic(IntegratorOptions o, double tEnd) {
  const double tStart = endTime();
  if (!(tEnd > tStart)) {
    std::ostringstream os;
    os.precision(17);
    os << "must be after the start time " << tStart;
    throw InputError(os.str());
  }
  auto a = std::make_unique<DynamicAnalysis>(o, tEnd);
  DynamicAnalysis& ref = *a;
  analyses_.push_back(std::move(a));
  return ref;
}

bool Model::writesLoadFactor() const {
  // A model with statics reports the load factor of every row (a load-displacement path
  // is then two columns of sensors.csv).
  for (const auto& a : analyses_)
    if (a->name() == "static") return true;
  return false;
}

EigenAnalysis& Model::addEigen(EigenAnalysisOptions o) {
  o.consistent = analyses_.empty() || analyses_.back()->name() != "dynamic";
  auto a = std::make_unique<EigenAnalysis>(o);
  EigenAnalysis& ref = *a;
  analyses_.push_back(std::move(a));
  return ref;
}

Analysis& Model::addAnalysis(std::unique_ptr<Analysis> a) {
  require(a != nullptr, "Model::addAnalysis: null analysis");
  analyses_.push_back(std::move(a));
  return *analyses_.back();
}

InputError Model::located(const InputError& e) const {
  // Parts a tag makes for several components are named "<tag name>:<component>".
  auto it = sources_.find(e.component());
  if (it == sources_.end()) it = sources_.find(e.component().substr(0, e.component().find(':')));
  if (e.located() || it == sources_.end()) return e;
  return InputError::atLocation(it->second + ": " + e.what());
}

void Model::finalize() {
  try {
    if (!system_->finalized()) system_->finalize();
  } catch (const InputError& e) {
    throw located(e);
  }
}

State Model::initialState() {
  finalize();
  try {
    return system_->makeState(t0_);
  } catch (const InputError& e) {
    throw located(e);
  }
}

namespace {

// Forwards an analysis' progress to the observer.
struct ProgressForward {
  RunObserver* o;
  void operator()(double f, double t) const {
    if (o) o->progress(f, t);
  }
};

void recordFailure(RunResult& r, FailureKind kind, const std::string& why, double t) {
  r.status = RunStatus::Failed;
  r.failure = kind;
  r.reason = why;
  r.failureTime = t;
}

}  // namespace

RunResult Model::run(const RunSettings& settings) {
  require(!analyses_.empty(), "Model::run: the model has no analysis");
  RunResult result;
  result.time = t0_;
  std::unique_ptr<Output> out;
  State s;
  try {
    finalize();
    OutputOptions opt = output_;
    opt.dir = settings.outDir;
    opt.loadFactorColumn = writesLoadFactor();
    opt.stem = settings.stem;
    opt.allLoadSteps = settings.allLoadSteps;
    opt.keepTable = settings.keepTable;
    out = std::make_unique<Output>(*system_, sensors_, opt);
    s = initialState();
  } catch (const InputError& e) {
    recordFailure(result, FailureKind::Input, e.what(), t0_);
    return result;
  } catch (const NumericalError& e) {
    recordFailure(result, FailureKind::Numerical, e.what(), std::isnan(e.time()) ? t0_ : e.time());
    return result;
  } catch (const std::exception& e) {
    recordFailure(result, FailureKind::Other, describe(e), t0_);
    return result;
  }
  RunObserver* obs = settings.observer;
  if (obs) obs->started(*out, s);
  RunControl rc;
  rc.stop = settings.stop;
  rc.progress = ProgressForward{obs};
  try {
    for (auto& a : analyses_) {
      if (obs) obs->analysisStarted(*a);
      const bool complete = a->run(*system_, s, *out, rc);
      if (obs) obs->analysisFinished(*a);
      if (!complete) {
        result.status = RunStatus::Interrupted;
        result.reason = "stopped by a signal";
        break;
      }
    }
  } catch (const NumericalError& e) {
    recordFailure(result, FailureKind::Numerical, e.what(), std::isnan(e.time()) ? s.t : e.time());
  } catch (const InputError& e) {
    recordFailure(result, FailureKind::Input, located(e).what(), s.t);
  } catch (const std::exception& e) {
    recordFailure(result, FailureKind::Other, describe(e), s.t);
  }
  try {
    out->finish(s);
  } catch (const std::exception& e) {
    if (result.status == RunStatus::Completed)
      recordFailure(result, FailureKind::Other, std::string("writing the final frame failed: ") + e.what(), s.t);
    else
      result.reason += std::string("; writing the final frame failed: ") + e.what();
  }
  result.time = s.t;
  result.counters = rc.counters;
  result.sensors = out->table();
  result.rows = out->rows();
  result.frames = out->frames();
  result.csvPath = out->csvPath();
  result.pvdPath = out->pvdPath();
  return result;
}

}  // namespace slidebeam
