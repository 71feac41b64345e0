// The uniform interface of everything that contributes equations to a model:
// elements (beams, masses, bodies), loads and constraints (docs/theory.md §T-4, docs/architecture.md).
#pragma once
#include <string>

#include <array>
#include <memory>
#include <vector>

#include "core/coordinate_owner.h"
#include "core/dof_map.h"
#include "core/eval.h"
#include "core/sparse_assembler.h"

namespace slidebeam {

class Drawing;
struct State;
class TimeFunction;

/// One reaction quantity a component reports: its column name in sensors.csv and the
/// component's own number for it (passed back to Component::reaction).
struct ReactionColumn {
  std::string name;
  int id;
};

/// Residual convention (docs/theory.md (T-16), (T-23)): r = inertia + internal − external + C_Qᵀλ,
/// and for a multiplier row r = C(Q, t). A component adds its share to the unified
/// residual vector and its tangent blocks to the iteration matrix.
class Component : public CoordinateOwner {
 public:
  explicit Component(std::string name) : name_(std::move(name)) {}
  virtual ~Component() = default;
  Component(const Component&) = delete;
  Component& operator=(const Component&) = delete;

  const std::string& name() const { return name_; }
  /// Name of this type of object in messages ("slidingBeam"). The scene layer names its
  /// tags the same way, so that a message points at what the user wrote.
  virtual std::string typeName() const = 0;

  /// Called before the DofMap is numbered: last chance to drive coordinates.
  virtual void prepare(DofMap&) {}
  /// Called once after the DofMap is finalized: cache unified indices, declare blocks.
  virtual void bind(const DofMap& dofs, SparseAssembler& pattern) = 0;
  /// r += this component's residual.
  virtual void addResidual(const Eval& e, double* r) const = 0;
  /// scale += |each term of this component's residual| (per element for a mesh, so that
  /// internal forces that cancel at a node still count): the force each equation
  /// balances (System::residualScale). Returns false when the component does not split
  /// its residual; the system then takes |its whole contribution|.
  virtual bool addResidualScale(const Eval&, double* scale) const { return false; }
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
  /// Topology events (docs/theory.md §T-14). Between time steps the dynamic analysis asks
  /// every component, in the order added, whether its discretization must change at the
  /// state e: a stretched mesh to re-reference, a domain to remove or to create. A
  /// component may post requests to the components it is attached to (a guide asks its
  /// beam for a new domain). Returns true when an event is due. Cheap: called every step.
  virtual bool planTopology(const Eval&) { return false; }
  /// Changes the discretization for the state e (the numbering of e is still the one
  /// before the event) and appends one sentence per change to `log`. Called on every
  /// component, in the order added, once any planned an event: a component attached to
  /// another re-derives here what it takes from it (nodes, active multipliers).
  virtual void adaptTopology(const Eval& e, DofMap& dofs, std::vector<std::string>& log) {}
  /// After the event's renumbering and binding: writes into s (new numbering) the values
  /// and rates of this component's coordinates that the event transferred or projected.
  /// Called in the order added, so a constraint may correct what its beam transferred.
  virtual void transferState(State& s) const {}

  /// Adds simple geometry for visualisation.
  virtual void draw(const Eval&, Drawing&) const {}

  /// The load that gravity g [m/s²] (global) exerts on this component's mass, scaled by
  /// `scale` (nullptr: 1) and the static load factor; nullptr for a massless component.
  /// Each massive component answers for its own mass distribution (a beam per unit
  /// length, a body at its centre of mass).
  virtual std::unique_ptr<Component> weight(const std::string& name, std::array<double, 2> g,
                                            std::shared_ptr<const TimeFunction> scale) const {
    return nullptr;
  }

  /// Reactions for the generic reaction sensor (output/reaction_sensor.h). `fields`
  /// lists the words a sensor may select (empty: the component reports no reactions);
  /// reactionColumns() turns a selection into the columns written, each answered by
  /// reaction(id, ...). `residual` is the full residual at the state (its driven rows
  /// are reaction forces); it is computed only when reactionsNeedResidual() is true.
  virtual std::vector<std::string> reactionFields() const { return {}; }
  /// The selection when a sensor names no fields (default: all of reactionFields()).
  virtual std::vector<std::string> defaultReactionFields() const { return reactionFields(); }
  virtual std::vector<ReactionColumn> reactionColumns(const std::vector<std::string>& fields) const;
  virtual bool reactionsNeedResidual() const { return false; }
  /// Whether the reactions are constraint forces: multipliers, or the residuals of driven
  /// rows (T-29). They balance accelerations, and so carry the parasitic modes of the time
  /// scheme, which the output filters out (docs/theory.md (T-33a)). A force element's
  /// reactions follow from positions and rates: false, the default.
  virtual bool reactionsAreConstraintForces() const { return false; }
  /// Value of reaction column `id` [N, N m, or the unit the column states]; NaN when not
  /// available at this state (written as an empty cell).
  virtual double reaction(int id, const Eval& e, const double* residual) const;

  std::string coordinateLabel(int i) const override {
    return typeName() + " '" + name_ + "' coordinate " + std::to_string(i);
  }
  std::string multiplierLabel(int i) const override {
    return typeName() + " '" + name_ + "' multiplier " + std::to_string(i);
  }

 private:
  std::string name_;
};

}  // namespace slidebeam
