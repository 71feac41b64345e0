// Static path following (docs/theory.md §T-13): the load factor λ becomes an unknown,
// fixed by one more equation, so that Newton passes limit points in load (displacement
// control) and in displacement too (arc length: Crisfield's cylindrical or spherical
// constraint, the root chosen by the angle with the previous increment). The loads and
// the controlled prescriptions scale with λ (State::loadFactor).
#pragma once
#include <atomic>
#include <functional>
#include <limits>
#include <string>
#include <vector>

#include "core/system.h"
#include "solvers/linear_solver.h"
#include "solvers/newton.h"

namespace slidebeam {

/// A scalar of the state that displacement control follows or a stop criterion reads
/// (a sensor component); `name` for messages ("load_point.u2").
struct PathProbe {
  std::string name;
  std::function<double(const State&)> value;
  explicit operator bool() const { return static_cast<bool>(value); }
};

struct PathOptions {
  enum class Method { Displacement, ArcLength } method = Method::ArcLength;
  /// Arc length: cylindrical ‖Δq‖² = Δs² or spherical ‖Δq‖² + ψ²Δλ² = Δs² (ψ = psi).
  bool spherical = false;
  double psi = 1.0;   ///< [m per unit λ] weight of λ in the spherical constraint
  PathProbe control;  ///< displacement control: the path parameter
  /// First increment: of λ (arc length: its length Δs follows from the tangent) or of
  /// the controlled value (displacement control) [unit of λ or of the probe].
  double firstStep = 0.01;
  double minStepRatio = 1e-6, maxStepRatio = 10;  ///< bounds of the step relative to the first
  int desiredIterations = 5;                      ///< the step grows or shrinks by √(desired/used), in [1/2, 2]
  int maxIncrements = 1000;
  double lambdaMax = std::numeric_limits<double>::infinity();  ///< stop at this λ (reached exactly)
  double lambdaMin = -std::numeric_limits<double>::infinity();
  PathProbe stopProbe;  ///< stop when it reaches stopValue (reached exactly)
  double stopValue = 0;
  double maxPathLength = std::numeric_limits<double>::infinity();
  bool detectCritical = true;  ///< determinant sign at every converged increment
  NewtonOptions newton{1e-10, 1e-10, 25, false, 0.25, false};
  LinearSolverKind linear = LinearSolverKind::Auto;
};

/// A critical point met between two converged increments.
struct PathEvent {
  std::string kind;   ///< "limit" (λ turns back) or "bifurcation" (det K changes sign, λ does not turn)
  int increment = 0;  ///< the first increment after it
  double lambda = 0;  ///< load factor there (limit: the quadratic interpolation's extremum)
  double path = 0;    ///< path length there
};

struct PathStats {
  int increments = 0, iterations = 0, jacobians = 0, bisections = 0;
  double lambda = 0, pathLength = 0;
  std::vector<PathEvent> events;
  std::string stopReason;  ///< what ended the path ("lambdaMax reached", ...)
};

class PathFollower {
 public:
  PathFollower(System& sys, PathOptions opt);
  /// Traces the path from the equilibrium s (at s.loadFactor), calling `accepted` after
  /// every converged increment. Returns false when *stop became true (s holds the last
  /// converged increment), true when a stop criterion is met. Throws NumericalError when
  /// an increment fails at the smallest step; s then holds the last converged increment.
  bool run(State& s, const std::function<void(const State&)>& accepted, const std::atomic<bool>* stop = nullptr);
  const PathStats& stats() const { return stats_; }

 private:
  class Increment;
  System& sys_;
  PathOptions opt_;
  std::unique_ptr<LinearSolver> lin_;
  bool analyzed_ = false;
  PathStats stats_;
};

}  // namespace slidebeam
