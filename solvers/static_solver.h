// Static equilibrium r(Q, 0, 0, λ, t0) = 0, C = 0 by Newton's method with load
// increments (docs/theory.md §T-8.1). Domain boundaries that are unknowns are solved for
// too: statics decides which material point sits at a guide opening.
#pragma once
#include <atomic>
#include <functional>

#include "core/system.h"
#include "solvers/newton.h"

namespace slidebeam {

struct StaticOptions {
  int loadSteps = 1;      ///< equal load increments (applied loads are scaled, not motions)
  int maxBisections = 6;  ///< halvings of a load increment that fails to converge
  NewtonOptions newton{1e-10, 1e-10, 30, false, 0.25, false};
  LinearSolverKind linear = LinearSolverKind::Auto;
};

struct StaticStats {
  int loadSteps = 0, bisections = 0;
  NewtonStats newton;
};

class StaticSolver {
 public:
  StaticSolver(System& sys, StaticOptions opt);
  /// Solves at time s.t, starting from s, with zero rates and accelerations (driven
  /// coordinates at their values at s.t); afterwards the initial rates of s are restored. `loadStep` is called after
  /// each converged increment with its load factor. Throws NumericalError.
  /// With `stop`, returns false after the converged increment at which *stop became
  /// true (s then holds that increment's state); true when the full load is reached.
  bool solve(State& s, const std::function<void(const State&, double)>& loadStep = {},
             const std::atomic<bool>* stop = nullptr);
  const StaticStats& stats() const;

 private:
  class Problem;
  System& sys_;
  StaticOptions opt_;
  NewtonSolver newton_;
  mutable StaticStats stats_;
};

}  // namespace slidebeam
