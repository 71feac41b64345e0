// Scene tags of elements/: beams, masses, initial fields, loads and beam sensors.
#include "elements/scene_tags.h"

#include "core/errors.h"

#include <sstream>

#include "elements/beam_ge2d.h"
#include "elements/beam_sensor.h"
#include "elements/loads/distributed_load.h"
#include "elements/loads/point_load.h"
#include "elements/loads/body_load.h"
#include "elements/point_mass2d.h"
#include "elements/rigid_body2d.h"
#include "elements/body_sensor.h"
#include "elements/scene_helpers.h"
#include "elements/sliding_beam2d.h"

namespace slidebeam {
namespace {

// A guard against typos like elements="1e9" exhausting memory (a beam of 10 million
// elements needs about 10 GB in the solver).
constexpr int kMaxElements = 10'000'000;

std::vector<std::array<double, 2>> parseNodes(const Tag& t) {
  std::vector<std::array<double, 2>> pts;
  std::istringstream is(t.str("nodes"));
  std::string item;
  while (std::getline(is, item, ';')) {
    std::istringstream it(item);
    std::string a, b, extra;
    if (!(it >> a)) continue;
    if (!(it >> b) || (it >> extra)) t.fail("nodes", "write points as 'x y; x y; ...'");
    try {
      pts.push_back({evaluate(a, t.params()), evaluate(b, t.params())});
    } catch (const InputError& e) {
      t.fail("nodes", e.what());
    }
  }
  if (pts.size() < 2) t.fail("nodes", "needs at least two points");
  return pts;
}

void beamTag(const Tag& t, SceneBuilder& b) {
  const std::string name = b.newName(t);
  const BeamSection sec = readSection(t);
  std::vector<std::array<double, 2>> pts;
  if (t.has("nodes")) {
    if (t.has("start") || t.has("end") || t.has("elements")) t.fail("nodes", "give either nodes or start/end/elements");
    pts = parseNodes(t);
  } else {
    const auto s = t.vector("start", 2), e = t.vector("end", 2);
    const int n = t.integer("elements", 1);
    if (n > kMaxElements) t.fail("elements", "more than " + std::to_string(kMaxElements) + " elements");
    const double sweep = t.number("sweep", 0.0);
    if (std::abs(sweep) >= 2 * M_PI) t.fail("sweep", "must be below 2π in magnitude");
    if (s == e) t.fail("end", "start and end coincide");
    pts = BeamGE2D::mesh({s[0], s[1]}, {e[0], e[1]}, n, sweep);
  }
  b.system().add(std::make_unique<BeamGE2D>(name, sec, pts, b.dofs()));
  t.noChildren();
}

void slidingBeamTag(const Tag& t, SceneBuilder& b) {
  const std::string name = b.newName(t);
  const BeamSection sec = readSection(t);
  const auto origin = t.vector("origin", {0.0, 0.0});
  const double angle = t.number("angle", 0.0);
  std::vector<SlidingBeam2D::DomainSpec> doms;
  for (const Tag& c : t.children()) {
    if (c.tag() != "domain") c.fail("", "only <domain> elements may appear inside <slidingBeam>");
    SlidingBeam2D::DomainSpec d;
    d.name = c.str("name");
    for (const auto& o : doms)
      if (o.name == d.name) c.fail("name", "domain name '" + d.name + "' is used twice");
    d.length = c.positive("length");
    d.elements = c.integer("elements", 1);
    if (d.elements > kMaxElements) c.fail("elements", "more than " + std::to_string(kMaxElements) + " elements");
    if (c.has("X0")) d.X0 = c.number("X0");
    c.finish();
    c.noChildren();
    doms.push_back(d);
  }
  if (doms.empty()) t.fail("", "a slidingBeam needs at least one <domain>");
  if (t.has("length")) {  // optional check of the total reference length
    double sum = 0;
    for (const auto& d : doms) sum += d.length;
    const double L = t.positive("length");
    if (std::abs(sum - L) > 1e-9 * std::max(1.0, L))
      t.fail("length", "the domain lengths add up to " + std::to_string(sum) + ", not " + std::to_string(L));
  }
  std::optional<double> endX0;
  if (t.has("endX0")) endX0 = t.number("endX0");
  auto beam = std::make_unique<SlidingBeam2D>(name, sec, doms, endX0, origin[0], origin[1], angle, b.dofs());
  if (t.has("collapseRatio")) beam->setCollapseRatio(t.positive("collapseRatio"));
  b.system().add(std::move(beam));
}

void initialTag(const Tag& t, SceneBuilder& b) {
  Beam2D& beam = b.ref<Beam2D>(t, "beam", "beam or slidingBeam");
  int domain = -1;
  if (t.has("domain")) {
    auto* sb = dynamic_cast<SlidingBeam2D*>(&beam);
    if (!sb) t.fail("domain", "domains exist on slidingBeam only");
    domain = parseDomain(t, "domain", *sb);
  }
  static const char* comps[3] = {"u1", "u2", "theta"};
  bool any = false;
  for (int c = 0; c < 3; ++c) {
    const std::string rate = std::string(comps[c]) + "dot";
    std::shared_ptr<Expression> v = t.has(comps[c]) ? t.expression(comps[c], {"xi"}) : nullptr;
    std::shared_ptr<Expression> r = t.has(rate) ? t.expression(rate, {"xi"}) : nullptr;
    if (v || r) beam.addInitialField(domain, c, v, r);
    any = any || v || r;
  }
  if (auto* sb = dynamic_cast<SlidingBeam2D*>(&beam); sb && t.has("boundary")) {
    const int k = parseBoundary(t, "boundary", *sb);
    sb->setInitialBoundaryRate(k, t.number("Xdot"));
    any = true;
  }
  if (!any) t.fail("", "give at least one of u1, u2, theta, u1dot, u2dot, thetadot (or boundary with Xdot)");
  t.noChildren();
}

// Elements [first, last] of the domains named by `domain` / `domains`, or all.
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
  return {sb->domain(d0).firstElement, sb->domain(d1).firstElement + sb->domain(d1).numElements - 1};
}

void distributedLoadTag(const Tag& t, SceneBuilder& b) {
  const std::string name = b.newName(t);
  Beam2D& beam = b.ref<Beam2D>(t, "beam", "beam or slidingBeam");
  const auto [e0, e1] = loadRange(t, beam);
  const std::array<double, 3> f{t.number("f1", 0.0), t.number("f2", 0.0), t.number("m", 0.0)};
  b.system().add(std::make_unique<DistributedLoad>(name, beam, e0, e1, f, t.timeFunction("scale")));
  t.noChildren();
}

void pointLoadTag(const Tag& t, SceneBuilder& b) {
  const std::string name = b.newName(t);
  const std::array<double, 3> f{t.number("F1", 0.0), t.number("F2", 0.0), t.number("M", 0.0)};
  if (t.has("mass")) {
    auto& m = b.ref<PointMass2D>(t, "mass", "pointMass");
    b.system().add(std::make_unique<NodalLoad>(name, std::vector<CoordId>{m.coord(0), m.coord(1)},
                                               std::vector<double>{f[0], f[1]}, t.timeFunction("scale")));
    return;
  }
  Beam2D& beam = b.ref<Beam2D>(t, "beam", "beam or slidingBeam");
  const double xi = readXi(t, beam, false);
  b.system().add(std::make_unique<PointLoad>(name, beam, xi, f, t.timeFunction("scale")));
  t.noChildren();
}

void gravityTag(const Tag& t, SceneBuilder& b) {
  const auto g = t.vector("g", 2);
  const auto scale = t.timeFunction("scale");
  const std::string base = b.newName(t);
  std::vector<Component*> targets;
  for (const auto& c : b.system().components()) targets.push_back(c.get());
  int k = 0;
  for (Component* c : targets) {
    const std::string n = base + ":" + c->name();
    if (auto* beam = dynamic_cast<Beam2D*>(c)) {
      const double m = beam->section().rhoA;
      b.system().add(std::make_unique<DistributedLoad>(n, *beam, 0, beam->numElements() - 1,
                                                       std::array<double, 3>{m * g[0], m * g[1], 0.0}, scale));
      ++k;
    } else if (auto* rb = dynamic_cast<RigidBody2D*>(c)) {
      b.system().add(std::make_unique<NodalLoad>(n, std::vector<CoordId>{rb->coord(0), rb->coord(1)},
                                                 std::vector<double>{rb->mass() * g[0], rb->mass() * g[1]}, scale));
      ++k;
    } else if (auto* pm = dynamic_cast<PointMass2D*>(c)) {
      b.system().add(std::make_unique<NodalLoad>(n, std::vector<CoordId>{pm->coord(0), pm->coord(1)},
                                                 std::vector<double>{pm->mass() * g[0], pm->mass() * g[1]}, scale));
      ++k;
    }
  }
  if (k == 0) t.fail("", "no beam, mass or rigid body is defined before <gravity>");
  t.noChildren();
}

void pointMassTag(const Tag& t, SceneBuilder& b) {
  const std::string name = b.newName(t);
  const auto p = t.vector("position", 2);
  b.system().add(std::make_unique<PointMass2D>(name, t.positive("m"), p[0], p[1], b.dofs()));
  t.noChildren();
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
  b.system().add(std::move(body));
  t.noChildren();
}

void bodyLoadTag(const Tag& t, SceneBuilder& b) {
  const std::string name = b.newName(t);
  auto& body = b.ref<RigidBody2D>(t, "body", "rigidBody");
  const auto p = t.vector("point", {0.0, 0.0});
  b.system().add(std::make_unique<BodyLoad>(name, body, std::array<double, 3>{t.number("F1", 0.0), t.number("F2", 0.0), t.number("M", 0.0)},
                                            std::array<double, 2>{p[0], p[1]}, t.timeFunction("scale")));
  t.noChildren();
}

void bodySensorTag(const Tag& t, SceneBuilder& b) {
  auto& body = b.ref<RigidBody2D>(t, "body", "rigidBody");
  b.scene().sensors.push_back(std::make_unique<BodySensor>(t.id(), body, t.fields("fields", BodySensor::validFields())));
  t.noChildren();
}

void momentumSensorTag(const Tag& t, SceneBuilder& b) {
  t.flag("momentum", true);
  b.scene().sensors.push_back(std::make_unique<MomentumSensor>(t.id()));
  t.noChildren();
}

void beamSensorTag(const Tag& t, SceneBuilder& b) {
  Beam2D& beam = b.ref<Beam2D>(t, "beam", "beam or slidingBeam");
  auto* sb = dynamic_cast<SlidingBeam2D*>(&beam);
  using W = BeamSensor::Where;
  W where = W::Xi;
  double value = 0;
  int kinds = 0;
  if (t.has("xi") || t.has("at")) { where = W::Xi; value = readXi(t, beam, false); ++kinds; }
  if (t.has("boundary")) {
    if (!sb) t.fail("boundary", "boundaries exist on slidingBeam only");
    where = W::Boundary;
    value = parseBoundary(t, "boundary", *sb);
    ++kinds;
  }
  if (t.has("axial")) { where = W::Axial; value = t.number("axial"); ++kinds; }
  if (t.has("material")) { where = W::Material; value = t.number("material"); ++kinds; }
  if (t.has("domain")) {
    if (!sb) t.fail("domain", "domains exist on slidingBeam only");
    where = W::Domain;
    value = parseDomain(t, "domain", *sb);
    ++kinds;
  }
  if (kinds != 1) t.fail("", "a beam sensor needs exactly one of xi, at, boundary, axial, material, domain");
  if (where != W::Domain) t.str("fields");  // required: which of u1 u2 theta X x y
  const std::vector<std::string> fields = t.fields("fields", BeamSensor::validFields(where));
  auto sensor = std::make_unique<BeamSensor>(t.id(), beam, where, value, fields);
  if (t.has("frame")) sensor->setFrame(&b.ref<RigidBody2D>(t, "frame", "rigidBody"));
  b.scene().sensors.push_back(std::move(sensor));
  t.noChildren();
}

}  // namespace

void registerElementTags(TagRegistry& r) {
  r.add("beam", beamTag);
  r.add("slidingBeam", slidingBeamTag);
  r.add("initial", initialTag);
  r.add("distributedLoad", distributedLoadTag);
  r.add("pointLoad", pointLoadTag);
  r.add("gravity", gravityTag);
  r.add("pointMass", pointMassTag);
  r.add("rigidBody", rigidBodyTag);
  r.add("bodyLoad", bodyLoadTag);
  r.addSensor("body", bodySensorTag);
  r.addSensor("momentum", momentumSensorTag);
  r.addSensor("beam", beamSensorTag);
}

}  // namespace slidebeam
