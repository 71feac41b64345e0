// Scene tags of loads: <distributedLoad>, <pointLoad>, <gravity>, <bodyLoad>.
#include "scene/tag_families.h"

#include <cmath>
#include <sstream>

#include "core/errors.h"
#include "elements/loads/body_load.h"
#include "elements/loads/distributed_load.h"
#include "elements/loads/point_load.h"
#include "elements/point_mass2d.h"
#include "elements/rigid_body2d.h"
#include "elements/sliding_beam2d.h"
#include "scene/attributes.h"

namespace slidebeam {
namespace {

std::pair<int, int> loadRange(const Tag& t, Beam2D& beam) {
  if (!t.has("domain") && !t.has("domains")) return {0, beam.numElements() - 1};
  auto* sb = dynamic_cast<SlidingBeam2D*>(&beam);
  if (!sb) t.fail(t.has("domain") ? "domain" : "domains", "domains exist on slidingBeam only");
  int d0, d1;
  if (t.has("domain")) {
    d0 = d1 = parseDomain(t, "domain", *sb);
  } else {
    const auto w = t.words("domains");
    if (w.size() != 2) t.fail("domains", "give the first and the last domain of the range");
    d0 = sb->domainIndex(w[0]);
    d1 = sb->domainIndex(w[1]);
    if (d0 < 0 || d1 < 0 || d1 < d0) t.fail("domains", "needs two domain names in beam order");
  }
  return sb->elementRange(d0, d1);
}

void distributedLoadTag(const Tag& t, SceneBuilder& b) {
  const std::string name = b.newName(t);
  Beam2D& beam = b.ref<Beam2D>(t, "beam", "beam or slidingBeam");
  const auto [e0, e1] = loadRange(t, beam);
  const std::array<double, 3> f{t.number("f1", 0.0), t.number("f2", 0.0), t.number("m", 0.0)};
  b.model().add(std::make_unique<DistributedLoad>(name, beam, e0, e1, f, t.timeFunction("scale")));
}

void pointLoadTag(const Tag& t, SceneBuilder& b) {
  const std::string name = b.newName(t);
  const std::array<double, 3> f{t.number("F1", 0.0), t.number("F2", 0.0), t.number("M", 0.0)};
  if (t.has("mass")) {
    auto& m = b.ref<PointMass2D>(t, "mass", "pointMass");
    b.model().add(std::make_unique<NodalLoad>(name, std::vector<CoordId>{m.coord(0), m.coord(1)},
                                              std::vector<double>{f[0], f[1]}, t.timeFunction("scale")));
    return;
  }
  Beam2D& beam = b.ref<Beam2D>(t, "beam", "beam or slidingBeam");
  const double xi = readXi(t, beam, false);
  b.model().add(std::make_unique<PointLoad>(name, beam, xi, f, t.timeFunction("scale")));
}

void gravityTag(const Tag& t, SceneBuilder& b) {
  const auto g = t.vector("g", 2);
  const auto scale = t.timeFunction("scale");
  // Every component added so far answers for its own mass (Component::weight).
  if (b.model().addGravity({g[0], g[1]}, scale, b.newName(t)) == 0)
    t.fail("", "no beam, mass or rigid body is defined before <gravity>");
}

void bodyLoadTag(const Tag& t, SceneBuilder& b) {
  const std::string name = b.newName(t);
  auto& body = b.ref<RigidBody2D>(t, "body", "rigidBody");
  const auto p = t.vector("point", {0.0, 0.0});
  b.model().add(std::make_unique<BodyLoad>(
      name, body, std::array<double, 3>{t.number("F1", 0.0), t.number("F2", 0.0), t.number("M", 0.0)},
      std::array<double, 2>{p[0], p[1]}, t.timeFunction("scale")));
}

}  // namespace

void registerLoadTags(TagRegistry& r) {
  r.add("distributedLoad", distributedLoadTag);
  r.add("pointLoad", pointLoadTag);
  r.add("gravity", gravityTag);
  r.add("bodyLoad", bodyLoadTag);
}

}  // namespace slidebeam
