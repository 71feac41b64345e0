// Reproducible random perturbations of model states for tangent tests.
#pragma once
#include <random>

#include "core/system.h"

namespace slidebeam::test {

/// Adds uniform noise of amplitude `amp` to the free coordinates, their rates and
/// accelerations, and to the multipliers; keeps driven coordinates on their functions.
void perturb(const System& sys, State& s, double amp, unsigned seed);

/// Full residual of `sys` as a function of the Newton unknowns (free Q and λ), with
/// rates and accelerations held, for FD checks of the k-part of the Jacobian.
Eigen::MatrixXd denseJacobian(System& sys, const State& s, const JacobianCoefficients& c);

}  // namespace slidebeam::test
