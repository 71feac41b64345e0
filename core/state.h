// The state of a model at one time: coordinates, rates and accelerations in the
// unified layout of DofMap (λ is stored in `z` at the multiplier indices).
#pragma once
#include <Eigen/Core>

#include "core/eval.h"

namespace slidebeam {

struct State {
  double t = 0;  ///< time [s]
  Eigen::VectorXd z, zd, zdd;
  /// Static load factor λ: scales applied loads and controlled prescriptions (1 in
  /// dynamics unless a path-following statics ended elsewhere).
  double loadFactor = 1.0;

  explicit State(int n = 0)
      : z(Eigen::VectorXd::Zero(n)), zd(Eigen::VectorXd::Zero(n)), zdd(Eigen::VectorXd::Zero(n)) {}
  Eval eval() const { return {t, z.data(), zd.data(), zdd.data(), loadFactor}; }
};

}  // namespace slidebeam
