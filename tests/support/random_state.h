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
/// checkTangents at s perturbed by `amp` with `seed` (the model's tangent test): fails the
/// calling test where ∂r/∂z differs by more than `k` or ∂r/∂ż, ∂r/∂z̈ by more than `dm`.
void expectExactTangents(System& sys, State s, double amp, unsigned seed, double k = 1e-6, double dm = 1e-7);

}  // namespace slidebeam::test
