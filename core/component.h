// The uniform interface of everything that contributes equations to a model:
// elements (beams, masses, bodies), loads and constraints (formulation.md §4, design.md).
#pragma once
#include <string>

#include "core/dof_map.h"
#include "core/sparse_assembler.h"

namespace slidebeam {

class Drawing;
struct State;

/// Where and when to evaluate. The three vectors use the unified layout of DofMap
/// (free Q, λ, driven Q); velocities and accelerations are meaningless for λ entries.
struct Eval {
  double t = 0;              ///< time [s]
  const double* z = nullptr;    ///< coordinates and multipliers
  const double* zd = nullptr;   ///< coordinate rates
  const double* zdd = nullptr;  ///< coordinate accelerations
  double loadFactor = 1.0;   ///< scale on applied loads (static load stepping)
};

/// Coefficients of the iteration matrix J = k ∂r/∂z + d ∂r/∂ż + m ∂r/∂z̈ that a time
/// integrator builds from the residual's three tangents (statics: k = 1, d = m = 0).
struct JacobianCoefficients {
  double k = 1, d = 0, m = 0;
};

/// Which account the work of a component goes to in the energy balance.
/// Internal components (inertia and internal forces) do no external work.
enum class WorkChannel { Internal, Load, Support, Guide };

/// Kinetic energy [J] and strain energy [J] of an element.
struct ElementEnergy {
  double kinetic = 0, strain = 0;
};

/// Linear momentum (px, py) [kg m/s] and angular momentum about the origin L [kg m²/s].
struct Momentum {
  double px = 0, py = 0, L = 0;
};

/// Residual convention (formulation.md §4): r = inertia + internal − external + C_Qᵀλ,
/// and for a multiplier row r = C(Q, t). A component adds its share to the unified
/// residual vector and its tangent blocks to the iteration matrix.
class Component {
 public:
  explicit Component(std::string name) : name_(std::move(name)) {}
  virtual ~Component() = default;
  Component(const Component&) = delete;
  Component& operator=(const Component&) = delete;

  const std::string& name() const { return name_; }
  /// Scene tag of this kind of object, used in messages ("slidingBeam").
  virtual std::string kind() const = 0;

  /// Called before the DofMap is numbered: last chance to drive coordinates.
  virtual void prepare(DofMap&) {}
  /// Called once after the DofMap is finalized: cache unified indices, declare blocks.
  virtual void bind(const DofMap& dofs, SparseAssembler& pattern) = 0;
  /// r += this component's residual.
  virtual void addResidual(const Eval& e, double* r) const = 0;
  /// J += this component's contribution to the iteration matrix.
  virtual void addJacobian(const Eval& e, const JacobianCoefficients& c, SparseAssembler& J) const = 0;

  /// Writes the initial values and rates of this component's coordinates into `s`.
  virtual void initialize(State& s) const {}

  virtual WorkChannel workChannel() const { return WorkChannel::Internal; }
  virtual ElementEnergy energy(const Eval&) const { return {}; }
  virtual Momentum momentum(const Eval&) const { return {}; }
  /// Throws InputError when the initial state violates what the component requires
  /// (a joint whose markers do not meet); called once the initial state is set.
  virtual void checkInitial(const Eval&) const {}
  /// Throws NumericalError when the state is outside the component's valid range
  /// (for example a collapsed variable domain).
  virtual void checkState(const Eval&) const {}
  /// Adds simple geometry for visualisation.
  virtual void draw(const Eval&, Drawing&) const {}

  /// Describes local coordinate or multiplier number `i` for messages.
  virtual std::string coordinateLabel(int i) const { return kind() + " '" + name_ + "' coordinate " + std::to_string(i); }
  virtual std::string multiplierLabel(int i) const { return kind() + " '" + name_ + "' multiplier " + std::to_string(i); }

 private:
  std::string name_;
};

}  // namespace slidebeam
