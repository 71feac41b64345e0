// Random single elements for the kernel tests (tests/unit/test_simd_pack.cpp,
// test_dual.cpp): the cantilever's section, and sliding and BeamGE2D elements with their
// coordinates, rates and accelerations drawn from fixed ranges.
#pragma once
#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "elements/sliding_element.h"

namespace slidebeam::test {

class ElementSamples : public ::testing::Test {
 protected:
  BeamSection sec{2.0e6, 8.333e5, 6.667e3, 200.0, 0.6667};
  double irho[3] = {200.0, 200.0, 0.6667};
  std::mt19937 gen{17};
  double u(double a, double b) { return std::uniform_real_distribution<double>(a, b)(gen); }

  /// An element of ξ-length 0.01 … 0.1 inside a domain of length 1 … 5, its boundaries
  /// displaced (a = X_{i+1}, b = X_i), moving and accelerating.
  struct Sliding {
    SlidingElementConstants E;
    double q[8], qd[8], qdd[8];
  };
  Sliding sliding() {
    Sliding s;
    const double xi0 = u(0.0, 1.0), xi1 = xi0 + u(1.0, 5.0), xa = u(xi0, xi1 - 0.1);
    s.E = SlidingElementConstants::make(xa, xa + u(0.01, 0.1), xi0, xi1);
    for (int j = 0; j < 8; ++j) {
      s.q[j] = u(-0.2, 0.2);
      s.qd[j] = u(-1, 1);
      s.qdd[j] = u(-1, 1);
    }
    s.q[6] = xi1 + u(-0.3, 0.3);
    s.q[7] = xi0 + u(-0.05, 0.05);
    return s;
  }
  /// A BeamGE2D element of length 0.005 … 0.2 at any angle β.
  struct Ge {
    double h, beta, cb, sb;
    double q[6], qd[6], qdd[6];
  };
  Ge ge() {
    Ge g;
    g.h = u(0.005, 0.2);
    g.beta = u(-3.0, 3.0);
    g.cb = std::cos(g.beta);
    g.sb = std::sin(g.beta);
    for (int j = 0; j < 6; ++j) {
      g.q[j] = u(-0.3, 0.3);
      g.qd[j] = u(-1, 1);
      g.qdd[j] = u(-5, 5);
    }
    return g;
  }
};

}  // namespace slidebeam::test
