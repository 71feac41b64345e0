// Scene tags of beams: <beam>, <slidingBeam> with its <domain>s, and <initial> fields.
#include "scene/tag_families.h"

#include <cmath>
#include <sstream>

#include "core/errors.h"
#include "elements/beam_ge2d.h"
#include "elements/sliding_beam2d.h"
#include "scene/attributes.h"

namespace slidebeam {
namespace {

// A guard against typos like elements="1e9" exhausting memory (a beam of 10 million
// elements needs about 10 GB in the solver).
constexpr int kMaxElements = 10'000'000;

std::vector<std::array<double, 2>> parseNodes(const Tag& t, const std::string& attr = "nodes") {
  std::vector<std::array<double, 2>> pts;
  std::istringstream is(t.str(attr));
  std::string item;
  while (std::getline(is, item, ';')) {
    std::istringstream it(item);
    std::string a, b, extra;
    if (!(it >> a)) continue;
    if (!(it >> b) || (it >> extra)) t.fail(attr, "write points as 'x y; x y; ...'");
    try {
      pts.push_back({evaluate(a, t.params()), evaluate(b, t.params())});
    } catch (const InputError& e) {
      t.fail(attr, e.what());
    }
  }
  if (pts.size() < 2) t.fail(attr, "needs at least two points");
  return pts;
}

void beamTag(const Tag& t, SceneBuilder& b) {
  const std::string name = b.newName(t);
  const BeamSection sec = readSection(t);
  std::vector<std::array<double, 2>> pts;
  if (t.has("nodes")) {
    if (t.has("start") || t.has("end") || t.has("elements") || t.has("corners"))
      t.fail("nodes", "give either nodes, corners/elements or start/end/elements");
    pts = parseNodes(t);
  } else if (t.has("corners")) {
    // A frame of straight members with rigid corners: `elements` per member.
    if (t.has("start") || t.has("end") || t.has("sweep")) t.fail("corners", "give either corners or start/end");
    const std::vector<std::array<double, 2>> c = parseNodes(t, "corners");
    const int n = t.integer("elements", 1);
    if (static_cast<double>(n) * (c.size() - 1) > kMaxElements)
      t.fail("elements", "more than " + std::to_string(kMaxElements) + " elements");
    b.countElements(t, static_cast<double>(n) * (c.size() - 1));
    pts.push_back(c.front());
    for (std::size_t k = 0; k + 1 < c.size(); ++k) {
      if (c[k] == c[k + 1])
        t.fail("corners", "corners " + std::to_string(k + 1) + " and " + std::to_string(k + 2) + " coincide");
      const auto m = BeamGE2D::mesh(c[k], c[k + 1], n, 0.0);
      pts.insert(pts.end(), m.begin() + 1, m.end());
    }
  } else {
    const auto s = t.vector("start", 2), e = t.vector("end", 2);
    const int n = t.integer("elements", 1);
    if (n > kMaxElements) t.fail("elements", "more than " + std::to_string(kMaxElements) + " elements");
    const double sweep = t.number("sweep", 0.0);
    if (std::abs(sweep) >= 2 * M_PI) t.fail("sweep", "must be below 2π in magnitude");
    if (s == e) t.fail("end", "start and end coincide");
    b.countElements(t, n);
    pts = BeamGE2D::mesh({s[0], s[1]}, {e[0], e[1]}, n, sweep);
  }
  b.model().add(std::make_unique<BeamGE2D>(name, sec, pts, b.dofs()));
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
    d.elements = c.integer("elements", 0);  // 0: an outer domain that starts empty (§T-14.4)
    if (d.elements > kMaxElements) c.fail("elements", "more than " + std::to_string(kMaxElements) + " elements");
    if (c.has("X0")) d.X0 = c.number("X0");
    c.finish();
    doms.push_back(d);
  }
  if (doms.empty()) t.fail("", "a slidingBeam needs at least one <domain>");
  double total = 0;
  for (const auto& d : doms) total += d.elements;
  b.countElements(t, total);
  if (t.has("length")) {  // optional check of the total reference length
    double sum = 0;
    for (const auto& d : doms) sum += d.length;
    const double L = t.positive("length");
    if (std::abs(sum - L) > 1e-9 * std::max(1.0, L))
      t.fail("length", "the domain lengths add up to " + exactNumber(sum) + ", not " + exactNumber(L));
  }
  std::optional<double> endX0;
  if (t.has("endX0")) endX0 = t.number("endX0");
  auto beam = std::make_unique<SlidingBeam2D>(name, sec, doms, endX0, origin[0], origin[1], angle, b.dofs());
  if (t.has("collapseRatio")) beam->setCollapseRatio(t.positive("collapseRatio"));
  // Topology events (docs/theory.md §T-14, docs/scene-format.md).
  SlidingBeam2D::Rereferencing r;
  if (t.has("remeshRatio")) {
    r.ratio = t.number("remeshRatio");
    r.ratioGiven = true;
    if (!(r.ratio == 0 || r.ratio > 1)) t.fail("remeshRatio", "must be above 1 (or 0: never re-reference)");
  }
  if (t.has("minDomainLength")) r.minLength = t.positive("minDomainLength");
  if (t.has("birthLength")) r.birthLength = t.positive("birthLength");
  try {
    beam->setRereferencing(r);
  } catch (const InputError& e) {
    t.fail(t.has("birthLength") ? "birthLength" : "minDomainLength", e.what());
  }
  b.model().add(std::move(beam));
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
}

// Elements [first, last] of the domains named by `domain` / `domains`, or all.

}  // namespace

void registerBeamTags(TagRegistry& r) {
  r.add("beam", beamTag);
  r.add("slidingBeam", slidingBeamTag);
  r.add("initial", initialTag);
}

}  // namespace slidebeam
