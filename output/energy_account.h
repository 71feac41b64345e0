// Energy balance of a run (docs/theory.md §T-9): kinetic and strain energy, and the
// work done on the model by each work channel — loads, supports (driven coordinates
// and support constraints) and guides (the guide-opening term).
//
// With the Euler–Lagrange residual r = r_int + r_ext, Q̇ᵀ r_int = d/dt (T + W_int), so
//   d/dt (T + W_int) = −Q̇ᵀ r_ext (over all coordinates) + Σ_driven ṗ_j R_j,
// R_j being the residual at driven row j (its reaction). Work increments use the
// trapezoidal rule in displacement, ½ (f_n + f_{n+1})·(Q_{n+1} − Q_n), which for the
// trapezoidal time integrator makes the discrete balance of a linear model exact.
#pragma once
#include <Eigen/Core>
#include <array>

#include "core/component.h"
#include "core/state.h"

namespace slidebeam {

class System;

class EnergyAccount {
 public:
  /// Starts the balance at state s (works set to zero).
  void start(const System& sys, const State& s);
  /// Adds the work done from the previous state to s. The works need every step; the
  /// kinetic and strain energies (a loop over every element) only where they are read:
  /// with `energies` false they keep their last values until the next update with true.
  void update(const System& sys, const State& s, bool energies = true);

  /// After a topology event at s that changed T + W_int by dE [J] (docs/theory.md
  /// §T-14.5): dE goes to the transfer channel, and the work increments start again at s.
  void event(const System& sys, const State& s, double dE);
  double kinetic() const { return kinetic_; }
  /// Total energy change of topology events [J].
  double transfer() const { return transfer_; }
  double strain() const { return strain_; }
  double work(WorkChannel ch) const { return work_[static_cast<int>(ch)]; }
  /// (T + W_int) − (T + W_int)(start) − all work − transfer: zero for an exact balance [J].
  double balance() const;
  bool started() const { return started_; }
  /// The full residual at the last state started or updated with (sensors reuse it).
  const Eigen::VectorXd& residual() const { return prev_.rTotal; }

 private:
  struct Snapshot {
    Eigen::VectorXd z;
    std::array<Eigen::VectorXd, 4> r;  ///< residual of each work channel
    Eigen::VectorXd rTotal;            ///< their sum
  };
  void snapshot(const System& sys, const State& s, Snapshot& into) const;
  Snapshot prev_, cur_;  // cur_ is scratch: the buffers are reused every step
  double kinetic_ = 0, strain_ = 0, e0_ = 0;
  double work_[4] = {0, 0, 0, 0};
  double transfer_ = 0;
  bool started_ = false;
};

}  // namespace slidebeam
