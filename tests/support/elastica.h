// Independent reference: the planar Reissner (extensible, shearable) elastica of a
// cantilever under a dead tip force, solved by shooting on the root moment with RK4.
#pragma once

namespace slidebeam::test {

struct ElasticaTip {
  double u1, u2, theta;  ///< tip displacement and rotation
};

/// Cantilever along e1 of length L clamped at 0, tip force (Fx, Fy); section EA, GA, EI.
ElasticaTip shootElastica(double L, double EA, double GA, double EI, double Fx, double Fy, int steps = 4000);

}  // namespace slidebeam::test
