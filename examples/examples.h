// Models written with the C++ API (model/model.h), one file each. Each mirrors a shipped
// XML scene; tests/integration/test_examples.cpp checks that both give the same sensors.
// Every example also builds as a program (examples/<name>) that runs the model and
// writes its output to output/<name>/.
#pragma once
#include "model/model.h"

namespace slidebeam::examples {

/// models/paper/sliding_spaghetti.xml: a cantilever retrieved into a guide under its
/// weight (the paper's extended sliding spaghetti).
struct SpaghettiParameters {
  int nIn = 100, nOut = 500;  ///< elements inside and outside the guide
  bool openingTerm = true;    ///< the guide-opening term (docs/theory.md §T-6.2)
  double a0 = 1, T = 2;       ///< peak retrieval acceleration [m/s²], ramp time [s]
  double dt = 5e-4, tEnd = 4;
};
Model slidingSpaghetti(const SpaghettiParameters& p = {});

/// models/benchmarks/spin_up.xml: Simo & Vu-Quoc's spin-up of a beam clamped to a hub.
struct SpinUpParameters {
  double w = 6, T = 15, L = 10;  ///< final rate [rad/s], spin-up time [s], length [m]
  int n = 20;
  double dt = 5e-3, tEnd = 30;
};
Model spinUp(const SpinUpParameters& p = {});

/// models/demos/vehicle_bridge.xml: a vehicle on a suspension crossing a flexible bridge.
struct VehicleBridgeParameters {
  double v = 20;  ///< vehicle speed [m/s]
  int n = 64;
  double L = 10, M = 100, k = 2e5, c = 2e3, x0 = 0.5, h = 0.5, g = 9.81;
  double dt = 1e-3, Tr = 0.1;
  double tEnd() const { return Tr / 2 + (9 - x0) / v; }
};
Model vehicleBridge(const VehicleBridgeParameters& p = {});

/// Runs a model into output/<name>/ and prints a one-line summary; the programs' main().
int runExample(Model& m, const std::string& name);

}  // namespace slidebeam::examples
