// The multibody system: owns the components and the coordinate numbering, and
// evaluates the residual and the iteration matrix that the solvers need. It knows
// nothing about beams; the solvers know nothing else.
#pragma once
#include <Eigen/Core>
#include <array>
#include <memory>
#include <string>
#include <vector>

#include "core/component.h"
#include "core/dof_map.h"
#include "core/sparse_assembler.h"
#include "core/state.h"

namespace slidebeam {

class System {
 public:
  System() = default;
  System(const System&) = delete;
  System& operator=(const System&) = delete;

  DofMap& dofs() { return dofs_; }
  const DofMap& dofs() const { return dofs_; }

  /// Registers a component; names must be unique (InputError otherwise).
  /// Returns a reference valid for the lifetime of the System.
  template <class T>
  T& add(std::unique_ptr<T> c) {
    T& ref = *c;
    addComponent(std::move(c));
    return ref;
  }
  /// Component by name, or nullptr.
  Component* find(const std::string& name) const;
  const std::vector<std::unique_ptr<Component>>& components() const { return components_; }

  /// Numbers the coordinates, binds every component and builds the matrix pattern.
  void finalize();
  bool finalized() const { return dofs_.finalized(); }
  int nUnknowns() const { return dofs_.nUnknowns(); }
  int size() const { return dofs_.size(); }

  /// The initial state at time t: components' initial values, driven coordinates on
  /// their functions; with `check`, components verify it (InputError, e.g. a joint
  /// whose markers do not meet). Tests of tangents on arbitrary states skip the check.
  State makeState(double t = 0, bool check = true) const;
  /// Sets value, rate and acceleration of every driven coordinate at s.t (controlled
  /// ones scaled by s.loadFactor).
  void applyDriven(State& s) const;

  /// r = residual over all unified rows (driven rows hold reaction forces).
  void residual(const Eval& e, Eigen::VectorXd& r) const;
  /// Residuals of the components of each work channel (indexed by WorkChannel), in one
  /// pass; their sum is residual().
  void channelResiduals(const Eval& e, std::array<Eigen::VectorXd, 4>& r) const;
  /// Per equation, Σ over components of |its contribution to the residual|: the force
  /// an equation balances, the scale against which its residual is small or not (one
  /// residual evaluation per component; for checks, not for every iteration).
  void residualScale(const Eval& e, Eigen::VectorXd& scale) const;
  /// Assembles the iteration matrix into matrix() (pattern fixed at finalize()).
  void jacobian(const Eval& e, const JacobianCoefficients& c);
  const CscMatrix& matrix() const { return assembler_.matrix(); }
  /// Asks every component whether a topology event is due at e (Component::planTopology).
  bool topologyDue(const Eval& e);
  /// Performs a topology event at s (docs/theory.md §T-14): every component adapts its
  /// discretization, coordinates and multipliers are numbered and bound again, and s is
  /// carried into the new layout (coordinates by id; multipliers by id while active, 0
  /// when new; then each component's transferState). Accelerations and multipliers are
  /// not consistent afterwards: the caller restarts its integrator. Returns the log.
  std::vector<std::string> adaptTopology(State& s);
  /// Throws NumericalError if any component reports an invalid state.
  void checkState(const Eval& e) const;
  /// Total kinetic and strain energy [J].
  ElementEnergy energy(const Eval& e) const;
  /// Total linear and angular momentum.
  Momentum momentum(const Eval& e) const;

 private:
  void addComponent(std::unique_ptr<Component> c);
  void bindAll();
  DofMap dofs_;
  std::vector<std::unique_ptr<Component>> components_;
  SparseAssembler assembler_;
};

}  // namespace slidebeam
