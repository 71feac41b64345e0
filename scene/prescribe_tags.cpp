// Scene tags of prescribed motion: <fix>, <prescribe>, and kinematic domain <boundary>.
#include "scene/tag_families.h"

#include <cmath>
#include <sstream>

#include "constraints/prescribed_coordinates.h"
#include "core/errors.h"
#include "elements/point_mass2d.h"
#include "elements/rigid_body2d.h"
#include "elements/sliding_beam2d.h"
#include "scene/attributes.h"

namespace slidebeam {
namespace {

int componentOf(const Tag& t, const std::string& attr, const std::string& c) {
  static const std::vector<std::string> names{"u1", "u2", "theta"};
  for (int i = 0; i < 3; ++i)
    if (names[i] == c) return i;
  const std::string near = nearestName(c, names);
  t.fail(attr, "unknown coordinate '" + c + "' (use u1, u2, theta" +
                   (near.empty() ? "" : "; did you mean '" + near + "'?") + ")");
}

// The coordinate of a beam node or a mass named by the tag.

CoordId coordinateOf(const Tag& t, SceneBuilder& b, const std::string& attr, const std::string& c) {
  if (t.has("body")) {
    auto& rb = b.ref<RigidBody2D>(t, "body", "rigidBody");
    if (c == "x") return rb.coord(0);
    if (c == "y") return rb.coord(1);
    if (c == "phi") return rb.coord(2);
    t.fail(attr, "a rigidBody has the coordinates x, y and phi");
  }
  if (t.has("mass")) {
    auto& m = b.ref<PointMass2D>(t, "mass", "pointMass");
    if (c == "x") return m.coord(0);
    if (c == "y") return m.coord(1);
    t.fail(attr, "a pointMass has the coordinates x and y");
  }
  Beam2D& beam = b.ref<Beam2D>(t, "beam", "beam or slidingBeam");
  const double xi = readXi(t, beam, true);
  return beam.coord(beam.nodeAt(xi), componentOf(t, attr, c));
}

// The value of a coordinate at rest: beam coordinates are displacements (0); masses
// and bodies keep their initial position.
double restValue(const Tag& t, SceneBuilder& b, const std::string& c) {
  if (t.has("mass")) return b.ref<PointMass2D>(t, "mass", "pointMass").initialPosition()[c == "x" ? 0 : 1];
  if (t.has("body")) return b.ref<RigidBody2D>(t, "body", "rigidBody").initialPose()[c == "x" ? 0 : c == "y" ? 1 : 2];
  return 0.0;
}

void fixTag(const Tag& t, SceneBuilder& b) {
  const std::string name = b.newName(t);
  std::vector<PrescribedCoordinates::Item> items;
  if (t.flag("allNodes", false)) {
    if (t.has("xi") || t.has("at")) t.fail("allNodes", "give either allNodes or xi/at");
    Beam2D& beam = b.ref<Beam2D>(t, "beam", "beam or slidingBeam");
    for (const auto& c : t.words("coordinates")) {
      const int comp = componentOf(t, "coordinates", c);
      for (int n = 0; n < beam.numNodes(); ++n)
        items.push_back({beam.coord(n, comp), std::make_shared<ConstantFunction>(0.0), c + "_" + std::to_string(n)});
    }
    b.model().add(std::make_unique<PrescribedCoordinates>(name, items));
    return;
  }
  const std::vector<std::string> coords = t.words("coordinates");
  const std::vector<double> offsets = t.vector("offsets", std::vector<double>(coords.size(), 0.0));
  if (offsets.size() != coords.size())
    t.fail("offsets", "give one offset per coordinate (" + std::to_string(coords.size()) + ")");
  const bool controlled = t.flag("controlled", false);
  if (controlled && !t.has("offsets"))
    t.fail("controlled", "a controlled <fix> needs offsets (scaled by the load factor)");
  for (std::size_t i = 0; i < coords.size(); ++i) {
    const std::string& c = coords[i];
    const CoordId id = coordinateOf(t, b, "coordinates", c);
    for (const auto& it : items)
      if (it.coord == id) t.fail("coordinates", "'" + c + "' is listed twice");
    const double v = restValue(t, b, c);
    items.push_back({id, std::make_shared<ConstantFunction>(v + offsets[i]), c, {controlled, v}});
  }
  b.model().add(std::make_unique<PrescribedCoordinates>(name, items));
}

void prescribeTag(const Tag& t, SceneBuilder& b) {
  const std::string name = b.newName(t);
  const std::string c = t.str("coordinate");
  const CoordId id = coordinateOf(t, b, "coordinate", c);
  TimeFunctionPtr f;
  if (t.has("value")) {
    f = t.timeFunction("value", "velocity", "acceleration");
  } else if (t.has("acceleration")) {
    try {
      f = std::make_shared<IntegratedAcceleration>(t.str("acceleration"), t.params(), b.model().startTime(),
                                                   t.number("initialValue", 0.0), t.number("initialRate", 0.0));
      f->eval(b.model().startTime());
    } catch (const Error& e) {
      t.fail("acceleration", e.what());
    }
  } else {
    t.fail("value", "give value (an expression of t) or acceleration");
  }
  const LoadControl control{t.flag("controlled", false), restValue(t, b, c)};
  b.model().add(
      std::make_unique<PrescribedCoordinates>(name, std::vector<PrescribedCoordinates::Item>{{id, f, c, control}}));
}

void boundaryTag(const Tag& t, SceneBuilder& b) {
  auto& beam = b.ref<SlidingBeam2D>(t, "beam", "slidingBeam");
  const int k = parseBoundary(t, "at", beam);
  const std::string who = "boundary " + t.str("at");
  if (!t.has("kinematic")) t.fail("kinematic", "give the boundary motion X_k(t) as an expression of t");
  beam.setBoundaryKinematic(k, t.timeFunction("kinematic", "velocity", "acceleration"), who);
}

}  // namespace

void registerPrescribeTags(TagRegistry& r) {
  r.add("fix", fixTag);
  r.add("prescribe", prescribeTag);
  r.add("boundary", boundaryTag);
}

}  // namespace slidebeam
