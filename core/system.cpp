#include "core/system.h"

#include "core/errors.h"

namespace slidebeam {
namespace {

// Runs one component's set-up step; an input error it raises without a location is
// tagged with the component's name, so that the scene layer can give it the line of
// the element that made the component (errors must never lose their line).
template <class F>
void asComponent(const Component& c, F&& step) {
  try {
    step();
  } catch (const InputError& e) {
    if (e.located() || !e.component().empty()) throw;
    throw InputError::inComponent(c.name(), e.what());
  }
}

}  // namespace

void System::addComponent(std::unique_ptr<Component> c) {
  require(!finalized(), "System::add after finalize()");
  require(c != nullptr, "System::add: null component");
  if (find(c->name()))
    throw InputError(c->typeName() + " '" + c->name() + "': the name is already used by another object");
  components_.push_back(std::move(c));
}

Component* System::find(const std::string& name) const {
  for (const auto& c : components_)
    if (c->name() == name) return c.get();
  return nullptr;
}

void System::finalize() {
  for (auto& c : components_) asComponent(*c, [&] { c->prepare(dofs_); });
  dofs_.finalize();
  bindAll();
}

void System::bindAll() {
  assembler_ = SparseAssembler(dofs_.nUnknowns());
  for (auto& c : components_) asComponent(*c, [&] { c->bind(dofs_, assembler_); });
  assembler_.finalize();
}

bool System::topologyDue(const Eval& e) {
  bool due = false;
  for (auto& c : components_) due = c->planTopology(e) || due;  // every component plans
  return due;
}

std::vector<std::string> System::adaptTopology(State& s) {
  require(finalized(), "System::adaptTopology before finalize()");
  std::vector<std::string> log;
  const std::vector<int> oldCoord = dofs_.coordinateIndices(), oldMult = dofs_.multiplierIndices();
  const Eval before = s.eval();
  for (auto& c : components_) c->adaptTopology(before, dofs_, log);
  dofs_.renumber();
  bindAll();
  State n(size());
  n.t = s.t;
  n.loadFactor = s.loadFactor;
  const std::vector<int> newCoord = dofs_.coordinateIndices(), newMult = dofs_.multiplierIndices();
  for (std::size_t id = 0; id < newCoord.size(); ++id) {
    n.z[newCoord[id]] = s.z[oldCoord[id]];
    n.zd[newCoord[id]] = s.zd[oldCoord[id]];
    n.zdd[newCoord[id]] = s.zdd[oldCoord[id]];
  }
  for (std::size_t id = 0; id < newMult.size(); ++id)
    if (newMult[id] >= 0 && oldMult[id] >= 0) n.z[newMult[id]] = s.z[oldMult[id]];
  applyDriven(n);
  for (const auto& c : components_) c->transferState(n);
  s = std::move(n);
  return log;
}

State System::makeState(double t, bool check) const {
  require(finalized(), "System::makeState before finalize()");
  State s(size());
  s.t = t;
  for (const auto& c : components_) asComponent(*c, [&] { c->initialize(s); });
  applyDriven(s);
  if (check)
    for (const auto& c : components_) asComponent(*c, [&] { c->checkInitial(s.eval()); });
  return s;
}

void System::applyDriven(State& s) const {
  for (const auto& d : dofs_.driven()) {
    const TimeValue v = d.f->eval(s.t);
    const double l = d.control.controlled ? s.loadFactor : 1.0;
    s.z[d.index] = d.control.base + l * (v.p - d.control.base);
    s.zd[d.index] = l * v.v;
    s.zdd[d.index] = l * v.a;
  }
}

void System::residual(const Eval& e, Eigen::VectorXd& r) const {
  r.setZero(size());
  for (const auto& c : components_) c->addResidual(e, r.data());
}

void System::channelResiduals(const Eval& e, std::array<Eigen::VectorXd, 4>& r) const {
  for (auto& v : r) v.setZero(size());
  for (const auto& c : components_) c->addResidual(e, r[static_cast<int>(c->workChannel())].data());
}

void System::residualScale(const Eval& e, Eigen::VectorXd& scale) const {
  scale.setZero(size());
  Eigen::VectorXd part(size());
  for (const auto& c : components_) {
    if (c->addResidualScale(e, scale.data())) continue;
    part.setZero();
    c->addResidual(e, part.data());
    scale += part.cwiseAbs();
  }
}

void System::jacobian(const Eval& e, const JacobianCoefficients& c) {
  assembler_.setZero();
  for (const auto& comp : components_) comp->addJacobian(e, c, assembler_);
}

void System::checkState(const Eval& e) const {
  for (const auto& c : components_) c->checkState(e);
}

ElementEnergy System::energy(const Eval& e) const {
  ElementEnergy t;
  for (const auto& c : components_) {
    const ElementEnergy x = c->energy(e);
    t.kinetic += x.kinetic;
    t.strain += x.strain;
  }
  return t;
}

}  // namespace slidebeam

namespace slidebeam {

Momentum System::momentum(const Eval& e) const {
  Momentum m;
  for (const auto& c : components_) {
    const Momentum x = c->momentum(e);
    m.px += x.px;
    m.py += x.py;
    m.L += x.L;
  }
  return m;
}

}  // namespace slidebeam
