// Scene tags of rigid bodies and particles: <rigidBody>, <pointMass>.
#include "scene/tag_families.h"

#include <cmath>
#include <sstream>

#include "core/errors.h"
#include "elements/point_mass2d.h"
#include "elements/rigid_body2d.h"
#include "scene/attributes.h"

namespace slidebeam {
namespace {

void pointMassTag(const Tag& t, SceneBuilder& b) {
  const std::string name = b.newName(t);
  const auto p = t.vector("position", 2);
  b.model().add(std::make_unique<PointMass2D>(name, t.positive("m"), p[0], p[1], b.dofs()));
}

void rigidBodyTag(const Tag& t, SceneBuilder& b) {
  const std::string name = b.newName(t);
  const auto p = t.vector("position", {0.0, 0.0});
  RigidBody2D::Shape shape;
  const std::string kind = t.choice("shape", {"box", "circle", "polygon"}, "box");
  if (kind == "box") {
    const auto sz = t.vector("size", {0.2, 0.2});
    shape.w = sz[0];
    shape.h = sz[1];
  } else if (kind == "circle") {
    shape.kind = RigidBody2D::Shape::Kind::Circle;
    shape.r = t.positive("radius");
  } else {
    shape.kind = RigidBody2D::Shape::Kind::Polygon;
    std::istringstream is(t.str("points"));
    std::string item;
    while (std::getline(is, item, ';')) {
      std::istringstream it(item);
      std::string a, c;
      if (!(it >> a)) continue;
      if (!(it >> c)) t.fail("points", "write points as 'x y; x y; ...'");
      try {
        shape.points.push_back({evaluate(a, t.params()), evaluate(c, t.params())});
      } catch (const InputError& e) {
        t.fail("points", e.what());
      }
    }
    if (shape.points.size() < 3) t.fail("points", "a polygon needs at least three points");
  }
  auto body = std::make_unique<RigidBody2D>(name, t.positive("m"), t.positive("J"),
                                            std::array<double, 3>{p[0], p[1], t.number("angle", 0.0)}, shape, b.dofs());
  const auto v = t.vector("velocity", {0.0, 0.0});
  body->setInitialRates({v[0], v[1], t.number("omega", 0.0)});
  b.model().add(std::move(body));
}

}  // namespace

void registerBodyTags(TagRegistry& r) {
  r.add("pointMass", pointMassTag);
  r.add("rigidBody", rigidBodyTag);
}

}  // namespace slidebeam
