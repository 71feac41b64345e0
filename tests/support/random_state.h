// Reproducible random perturbations of model states for tangent tests.
#pragma once
#include <random>

#include "core/system.h"

namespace slidebeam::test {

/// Adds uniform noise of amplitude `amp` to the free coordinates, their rates and
/// accelerations, and to the multipliers; keeps driven coordinates on their functions.
void perturb(const System& sys, State& s, double amp, unsigned seed);

/// The assembled iteration matrix as a dense matrix.
Eigen::MatrixXd denseJacobian(System& sys, const State& s, const JacobianCoefficients& c);

/// Max relative difference between the assembled tangents (∂r/∂z, ∂r/∂ż, ∂r/∂z̈ over
/// the Newton unknowns) and central differences of the assembled residual.
struct TangentCheck {
  double k = 0, d = 0, m = 0;
};
TangentCheck checkTangents(System& sys, const State& s);

}  // namespace slidebeam::test
