// Scene tags of sensors: <sensor> with beam, body, momentum or constraint.
#include "scene/tag_families.h"

#include <cmath>
#include <sstream>

#include "core/errors.h"
#include "elements/beam_sensor.h"
#include "elements/body_sensor.h"
#include "elements/rigid_body2d.h"
#include "elements/sliding_beam2d.h"
#include "output/reaction_sensor.h"
#include "scene/attributes.h"

namespace slidebeam {
namespace {

void bodySensorTag(const Tag& t, SceneBuilder& b) {
  auto& body = b.ref<RigidBody2D>(t, "body", "rigidBody");
  b.model().addSensor(std::make_unique<BodySensor>(t.id(), body, t.fields("fields", BodySensor::validFields())));
}

void momentumSensorTag(const Tag& t, SceneBuilder& b) {
  t.flag("momentum", true);
  b.model().addSensor(std::make_unique<MomentumSensor>(t.id()));
}

void beamSensorTag(const Tag& t, SceneBuilder& b) {
  Beam2D& beam = b.ref<Beam2D>(t, "beam", "beam or slidingBeam");
  auto* sb = dynamic_cast<SlidingBeam2D*>(&beam);
  using W = BeamSensor::Where;
  W where = W::Xi;
  double value = 0;
  int kinds = 0;
  if (t.has("xi") || t.has("at")) {
    where = W::Xi;
    value = readXi(t, beam, false);
    ++kinds;
  }
  if (t.has("boundary")) {
    if (!sb) t.fail("boundary", "boundaries exist on slidingBeam only");
    where = W::Boundary;
    value = parseBoundary(t, "boundary", *sb);
    ++kinds;
  }
  if (t.has("axial")) {
    where = W::Axial;
    value = t.number("axial");
    ++kinds;
  }
  if (t.has("material")) {
    where = W::Material;
    value = t.number("material");
    ++kinds;
  }
  if (t.has("domain")) {
    if (!sb) t.fail("domain", "domains exist on slidingBeam only");
    where = W::Domain;
    value = parseDomain(t, "domain", *sb);
    ++kinds;
  }
  if (kinds != 1) t.fail("", "a beam sensor needs exactly one of xi, at, boundary, axial, material, domain");
  if (where != W::Domain) t.str("fields");  // required: which of u1 u2 theta X x y
  // A domain sensor reports its length unless told otherwise (as before `elements` existed).
  const std::vector<std::string> fields = where == W::Domain && !t.has("fields")
                                              ? std::vector<std::string>{"length"}
                                              : t.fields("fields", BeamSensor::validFields(where));
  auto sensor = std::make_unique<BeamSensor>(t.id(), beam, where, value, fields);
  if (t.has("frame")) sensor->setFrame(&b.ref<RigidBody2D>(t, "frame", "rigidBody"));
  b.model().addSensor(std::move(sensor));
}

// A reaction sensor on any component that reports reactions (Component::reactionFields).
void constraintSensorTag(const Tag& t, SceneBuilder& b) {
  const std::string n = t.str("constraint");
  Component* c = b.model().find(n);
  if (!c) t.fail("constraint", "no object named '" + n + "' is defined before this point");
  const std::vector<std::string> valid = c->reactionFields();
  if (valid.empty()) t.fail("constraint", "'" + n + "' is a " + c->typeName() + ", which has no reactions");
  b.model().addSensor<ReactionSensor>(t.id(), *c,
                                      t.has("fields") ? t.fields("fields", valid) : c->defaultReactionFields());
}

}  // namespace

void registerSensorTags(TagRegistry& r) {
  r.addSensor("body", bodySensorTag);
  r.addSensor("momentum", momentumSensorTag);
  r.addSensor("beam", beamSensorTag);
  r.addSensor("constraint", constraintSensorTag);
}

}  // namespace slidebeam
