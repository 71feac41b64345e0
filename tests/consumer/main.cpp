// Builds and runs two models against the installed slidebeam: a cantilever under a tip
// load in C++ (against Timoshenko's small-deflection tip displacement) and the same
// cantilever from an XML scene. Exits non-zero when either disagrees.
#include <cmath>
#include <cstdio>

#include "constraints/prescribed_coordinates.h"
#include "elements/beam_ge2d.h"
#include "elements/beam_sensor.h"
#include "elements/loads/point_load.h"
#include "model/model.h"
#include "scene/standard_tags.h"

using namespace slidebeam;

namespace {

constexpr double L = 2, EA = 1e9, GA = 4e8, EI = 1e5, P = -10;

Model cantilever() {
  Model m;
  auto& beam = m.add<BeamGE2D>("beam", BeamSection{EA, GA, EI, 1.0, 1e-3}, BeamGE2D::mesh({0, 0}, {L, 0}, 32, 0.0));
  std::vector<PrescribedCoordinates::Item> clamp;
  for (int c = 0; c < 3; ++c) clamp.push_back({beam.coord(0, c), std::make_shared<ConstantFunction>(0.0), "u"});
  m.add<PrescribedCoordinates>("clamp", clamp);
  m.add<PointLoad>("load", beam, L, std::array<double, 3>{0, P, 0}, nullptr);
  m.addSensor<BeamSensor>("tip", beam, BeamSensor::Where::Xi, L, std::vector<std::string>{"u2"});
  m.addStatic();
  return m;
}

const char* kScene = R"(<scene>
  <beam name="beam" start="0 0" end="2 0" elements="32" EA="1e9" GA="4e8" EI="1e5" rhoA="1" rhoI="1e-3"/>
  <fix beam="beam" xi="0" coordinates="u1 u2 theta"/>
  <pointLoad beam="beam" xi="2" F2="-10"/>
  <sensor name="tip" beam="beam" xi="2" fields="u2"/>
  <static/>
</scene>)";

}  // namespace

int main() {
  const double exact = P * L * L * L / (3 * EI) + P * L / GA;  // linear Timoshenko
  Model m = cantilever();
  const RunResult r = m.run();
  if (!r.ok()) {
    std::fprintf(stderr, "consumer: C++ model failed: %s\n", r.reason.c_str());
    return 1;
  }
  const double api = r.sensors.last("tip.u2");
  Scene sc = loadSceneText(kScene, "consumer.xml", {}, allTags());
  const RunResult rx = sc.model.run();
  if (!rx.ok()) {
    std::fprintf(stderr, "consumer: XML model failed: %s\n", rx.reason.c_str());
    return 1;
  }
  const double xml = rx.sensors.last("tip.u2");
  // Linear elements converge at O(h²) in the bending deflection; 32 elements: < 1e-3.
  const bool ok = std::abs(api - exact) < 1e-3 * std::abs(exact) && std::abs(xml - api) < 1e-14 * std::abs(api);
  std::printf("consumer: tip deflection %.9g m (C++), %.9g m (XML), %.9g m (linear theory): %s\n", api, xml, exact,
              ok ? "ok" : "WRONG");
  return ok ? 0 : 1;
}
