// Scene tags of objects between two markers: <joint> and <springDamper>.
#include "scene/tag_families.h"

#include <cmath>
#include <sstream>

#include "constraints/joint.h"
#include "core/errors.h"
#include "elements/beam2d.h"
#include "elements/forces/spring_damper.h"
#include "elements/rigid_body2d.h"
#include "scene/attributes.h"

namespace slidebeam {
namespace {

// Marker <suffix>: on anything Attachable named by body<suffix> (at its reference point)
// or beam<suffix> (at a node, xi<suffix> or at<suffix>), or on ground; point<suffix> and
// angle<suffix> in the host's frame.
MarkerSpec readMarker(const Tag& t, SceneBuilder& b, const std::string& sfx) {
  const auto p = t.vector("point" + sfx, {0.0, 0.0});
  const double a = t.number("angle" + sfx, 0.0);
  if (t.has("body" + sfx)) {
    if (t.has("beam" + sfx)) t.fail("beam" + sfx, "give either body" + sfx + " or beam" + sfx);
    return MarkerSpec::on(b.ref<RigidBody2D>(t, "body" + sfx, "rigidBody").attachmentAt(0.0), p[0], p[1], a);
  }
  if (t.has("beam" + sfx)) {
    Beam2D& beam = b.ref<Beam2D>(t, "beam" + sfx, "beam or slidingBeam");
    return MarkerSpec::on(beam.attachmentAt(readXi(t, beam, true, sfx)), p[0], p[1], a);
  }
  return MarkerSpec::ground(p[0], p[1], a);
}

void jointTag(const Tag& t, SceneBuilder& b) {
  const std::string name = b.newName(t);
  const std::string type = t.choice("type", {"revolute", "rigid", "prismatic"}, "revolute");
  const Joint::Type jt = type == "revolute" ? Joint::Type::Revolute
                         : type == "rigid"  ? Joint::Type::Rigid
                                            : Joint::Type::Prismatic;
  MarkerSpec m1 = readMarker(t, b, "1"), m2 = readMarker(t, b, "2");
  b.model().add(std::make_unique<Joint>(name, jt, m1, m2, t.number("angleOffset", 0.0), b.dofs()));
}

void springTag(const Tag& t, SceneBuilder& b) {
  const std::string name = b.newName(t);
  MarkerSpec m1 = readMarker(t, b, "1"), m2 = readMarker(t, b, "2");
  std::optional<double> l0;
  if (t.has("length0")) l0 = t.number("length0");
  b.model().add(std::make_unique<SpringDamper>(name, m1, m2, t.number("k"), t.number("c", 0.0), l0));
}

}  // namespace

void registerMarkerTags(TagRegistry& r) {
  r.add("joint", jointTag);
  r.add("springDamper", springTag);
}

}  // namespace slidebeam
