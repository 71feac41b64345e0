// Scene tags of constraints/: nodal constraints, domain boundaries, supports, guides.
#include "constraints/scene_tags.h"

#include "core/errors.h"

#include <cmath>

#include "constraints/joint.h"
#include "constraints/moving_support.h"
#include "constraints/spring_damper.h"
#include "elements/rigid_body2d.h"
#include "constraints/prescribed_coordinates.h"
#include "constraints/prismatic_guide.h"
#include "constraints/reaction_sensor.h"
#include "elements/point_mass2d.h"
#include "elements/scene_helpers.h"

namespace slidebeam {
namespace {

int componentOf(const Tag& t, const std::string& attr, const std::string& c) {
  static const std::vector<std::string> names{"u1", "u2", "theta"};
  for (int i = 0; i < 3; ++i)
    if (names[i] == c) return i;
  const std::string near = nearestName(c, names);
  t.fail(attr, "unknown coordinate '" + c + "' (use u1, u2, theta" + (near.empty() ? "" : "; did you mean '" + near + "'?") + ")");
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
    b.system().add(std::make_unique<PrescribedCoordinates>(name, items));
    t.noChildren();
    return;
  }
  for (const auto& c : t.words("coordinates")) {
    const CoordId id = coordinateOf(t, b, "coordinates", c);
    for (const auto& it : items)
      if (it.coord == id) t.fail("coordinates", "'" + c + "' is listed twice");
    // Beam coordinates are displacements (fixed at 0); masses keep their initial position.
    double v = 0.0;
    if (t.has("mass")) v = b.ref<PointMass2D>(t, "mass", "pointMass").initialPosition()[c == "x" ? 0 : 1];
    if (t.has("body")) v = b.ref<RigidBody2D>(t, "body", "rigidBody").initialPose()[c == "x" ? 0 : c == "y" ? 1 : 2];
    items.push_back({id, std::make_shared<ConstantFunction>(v), c});
  }
  b.system().add(std::make_unique<PrescribedCoordinates>(name, items));
  t.noChildren();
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
      f = std::make_shared<IntegratedAcceleration>(t.str("acceleration"), t.params(), b.scene().t0,
                                                   t.number("initialValue", 0.0), t.number("initialRate", 0.0));
      f->eval(b.scene().t0);
    } catch (const InputError& e) {
      t.fail("acceleration", e.what());
    }
  } else {
    t.fail("value", "give value (an expression of t) or acceleration");
  }
  b.system().add(std::make_unique<PrescribedCoordinates>(name, std::vector<PrescribedCoordinates::Item>{{id, f, c}}));
  t.noChildren();
}

void boundaryTag(const Tag& t, SceneBuilder& b) {
  auto& beam = b.ref<SlidingBeam2D>(t, "beam", "slidingBeam");
  const int k = parseBoundary(t, "at", beam);
  const std::string who = "boundary " + t.str("at");
  if (!t.has("kinematic")) t.fail("kinematic", "give the boundary motion X_k(t) as an expression of t");
  beam.setBoundaryKinematic(k, t.timeFunction("kinematic", "velocity", "acceleration"), who);
  t.noChildren();
}

FrameSpec groundFrame(double x, double y, double angle) {
  FrameSpec f;
  f.lx = x;
  f.ly = y;
  f.angle = angle;
  return f;
}

// With body="name", the frame's point and angle are given in the body frame.
void mountOnBody(const Tag& t, SceneBuilder& b, FrameSpec& f) {
  if (!t.has("body")) return;
  auto& rb = b.ref<RigidBody2D>(t, "body", "rigidBody");
  for (int c = 0; c < 3; ++c) f.bodyCoords[c] = rb.coord(c);
}

void sectionTag(const Tag& t, SceneBuilder& b) {
  const std::string name = b.newName(t);
  auto& beam = b.ref<SlidingBeam2D>(t, "beam", "slidingBeam");
  const int k = parseBoundary(t, "at", beam);
  if (k == 0 || k == beam.numDomains())
    t.fail("at", "'" + t.str("at") + "' is an outer boundary: a spatially fixed section would make it depend on "
                 "the deformation, which the formulation does not allow (formulation.md §4); hold a material end "
                 "with <movingSupport> or <fix> instead");
  const double xi = beam.boundaryXi(k);
  const double x = t.number("x");
  const auto e1 = beam.toGlobal(1.0, 0.0);
  const auto o = beam.origin();
  FrameSpec f = groundFrame(o[0] + x * e1[0], o[1] + x * e1[1], std::atan2(e1[1], e1[0]));
  MovingSupport::Options opt;
  b.system().add(std::make_unique<MovingSupport>(name, beam, xi, f, opt, b.dofs()));
  t.noChildren();
}

void movingSupportTag(const Tag& t, SceneBuilder& b) {
  const std::string name = b.newName(t);
  auto& beam = b.ref<SlidingBeam2D>(t, "beam", "slidingBeam");
  const double xi = readXi(t, beam, true);
  const auto e1 = beam.toGlobal(1.0, 0.0);
  const auto p = t.vector("point", 2);
  FrameSpec f = groundFrame(p[0], p[1], t.number("angle", t.has("body") ? 0.0 : std::atan2(e1[1], e1[0])));
  f.gx = t.timeFunction("x");
  f.gy = t.timeFunction("y");
  mountOnBody(t, b, f);
  MovingSupport::Options opt;
  opt.axial = t.flag("axial", true);
  opt.transverse = t.flag("transverse", true);
  opt.rotation = t.flag("rotation", false);
  if (t.has("supplyRate")) opt.supplyRate = t.number("supplyRate");
  opt.reactionTerm = t.flag("reactionTerm", true);
  b.system().add(std::make_unique<MovingSupport>(name, beam, xi, f, opt, b.dofs()));
  t.noChildren();
}

void guideTag(const Tag& t, SceneBuilder& b) {
  const std::string name = b.newName(t);
  auto& beam = b.ref<SlidingBeam2D>(t, "beam", "slidingBeam");
  const int d = parseDomain(t, "domain", beam);
  const auto o = t.vector("opening", 2);
  const auto dir = t.vector("direction", {1.0, 0.0});
  if (std::hypot(dir[0], dir[1]) == 0.0) t.fail("direction", "must not be zero");
  PrismaticGuide::Options opt;
  opt.openingTerm = t.flag("openingTerm", true);
  opt.fixRotation = t.flag("fixRotation", false);
  FrameSpec f = groundFrame(o[0], o[1], std::atan2(dir[1], dir[0]));
  mountOnBody(t, b, f);
  b.system().add(std::make_unique<PrismaticGuide>(name, beam, d, f, opt, b.dofs()));
  t.noChildren();
}

// Marker <suffix>: on body<suffix>, on a beam node (beam<suffix> with xi<suffix> or
// at<suffix>), or on ground; point<suffix> and angle<suffix> in the parent frame.
MarkerSpec readMarker(const Tag& t, SceneBuilder& b, const std::string& sfx) {
  const auto p = t.vector("point" + sfx, {0.0, 0.0});
  const double a = t.number("angle" + sfx, 0.0);
  if (t.has("body" + sfx)) {
    if (t.has("beam" + sfx)) t.fail("beam" + sfx, "give either body" + sfx + " or beam" + sfx);
    return MarkerSpec::body(b.ref<RigidBody2D>(t, "body" + sfx, "rigidBody"), p[0], p[1], a);
  }
  if (t.has("beam" + sfx)) {
    Beam2D& beam = b.ref<Beam2D>(t, "beam" + sfx, "beam or slidingBeam");
    return MarkerSpec::beamNode(beam, readXi(t, beam, true, sfx), p[0], p[1], a);
  }
  return MarkerSpec::ground(p[0], p[1], a);
}

void jointTag(const Tag& t, SceneBuilder& b) {
  const std::string name = b.newName(t);
  const std::string type = t.choice("type", {"revolute", "rigid", "prismatic"}, "revolute");
  const Joint::Type jt = type == "revolute" ? Joint::Type::Revolute : type == "rigid" ? Joint::Type::Rigid : Joint::Type::Prismatic;
  MarkerSpec m1 = readMarker(t, b, "1"), m2 = readMarker(t, b, "2");
  b.system().add(std::make_unique<Joint>(name, jt, m1, m2, t.number("angleOffset", 0.0), b.dofs()));
  t.noChildren();
}

void springTag(const Tag& t, SceneBuilder& b) {
  const std::string name = b.newName(t);
  MarkerSpec m1 = readMarker(t, b, "1"), m2 = readMarker(t, b, "2");
  std::optional<double> l0;
  if (t.has("length0")) l0 = t.number("length0");
  b.system().add(std::make_unique<SpringDamper>(name, m1, m2, t.number("k"), t.number("c", 0.0), l0));
  t.noChildren();
}

void constraintSensorTag(const Tag& t, SceneBuilder& b) {
  const std::string n = t.str("constraint");
  Component* c = b.system().find(n);
  if (!c) t.fail("constraint", "no object named '" + n + "' is defined before this point");
  if (auto* p = dynamic_cast<PrescribedCoordinates*>(c)) {
    bool lambda = false;
    if (t.has("fields")) {
      for (const auto& f : t.words("fields")) {
        if (f == "lambda") lambda = true;
        else if (f != "reaction") t.fail("fields", "a fix/prescribe sensor has the fields reaction and lambda");
      }
    }
    b.scene().sensors.push_back(std::make_unique<ReactionSensor>(t.id(), *p, lambda));
  } else if (auto* s = dynamic_cast<MovingSupport*>(c)) {
    b.scene().sensors.push_back(std::make_unique<ReactionSensor>(t.id(), *s, t.fields("fields", ReactionSensor::supportFields())));
  } else if (auto* j = dynamic_cast<Joint*>(c)) {
    b.scene().sensors.push_back(std::make_unique<ReactionSensor>(t.id(), *j));
  } else if (auto* sd = dynamic_cast<SpringDamper*>(c)) {
    b.scene().sensors.push_back(std::make_unique<ReactionSensor>(t.id(), *sd));
  } else if (auto* g = dynamic_cast<PrismaticGuide*>(c)) {
    b.scene().sensors.push_back(std::make_unique<ReactionSensor>(t.id(), *g, t.fields("fields", ReactionSensor::guideFields())));
  } else {
    t.fail("constraint", "'" + n + "' is a " + c->kind() + ", which has no reactions");
  }
  t.noChildren();
}

}  // namespace

void registerConstraintTags(TagRegistry& r) {
  r.add("fix", fixTag);
  r.add("prescribe", prescribeTag);
  r.add("boundary", boundaryTag);
  r.add("section", sectionTag);
  r.add("movingSupport", movingSupportTag);
  r.add("prismaticGuide", guideTag);
  r.add("joint", jointTag);
  r.add("springDamper", springTag);
  r.addSensor("constraint", constraintSensorTag);
}

}  // namespace slidebeam
