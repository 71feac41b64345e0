#include "scene/attributes.h"

#include <sstream>

namespace slidebeam {

BeamSection readSection(const Tag& t) {
  BeamSection s;
  const bool direct = t.has("EA"), material = t.has("E");
  if (direct == material)
    t.fail("", "give the section either as EA, GA, EI, rhoA, rhoI or as E, nu, shearFactor, rho, b, h");
  if (direct) {
    s.EA = t.positive("EA");
    s.GA = t.positive("GA");
    s.EI = t.positive("EI");
    s.rhoA = t.positive("rhoA");
    s.rhoI = t.number("rhoI");
    if (s.rhoI < 0) t.fail("rhoI", "must not be negative");
  } else {
    const double nu = t.number("nu", 0.0);
    if (!(nu > -1 && nu < 0.5)) t.fail("nu", "must be in (-1, 0.5)");
    s = BeamSection::fromMaterial(t.positive("E"), nu, t.positive("shearFactor", 5.0 / 6.0), t.positive("rho"),
                                  t.positive("b"), t.positive("h"));
  }
  const std::string p = s.problem();
  if (!p.empty()) t.fail("", p);
  return s;
}

int parseBoundary(const Tag& t, const std::string& attr, const SlidingBeam2D& beam) {
  const std::string v = t.str(attr);
  const auto dot = v.rfind('.');
  std::vector<std::string> names;
  for (int k = 0; k < beam.numBoundaries(); ++k) names.push_back(beam.boundaryName(k));
  for (int i = 0; i < beam.numDomains(); ++i) names.push_back(beam.domain(i).name + ".end");
  if (dot != std::string::npos) {
    const int d = beam.domainIndex(v.substr(0, dot));
    const std::string side = v.substr(dot + 1);
    if (d >= 0 && side == "start") return d;
    if (d >= 0 && side == "end") return d + 1;
  }
  const std::string near = nearestName(v, names);
  t.fail(attr, "'" + v + "' is not a boundary of slidingBeam '" + beam.name() +
                   "' (use <domain>.start or <domain>.end" + (near.empty() ? "" : ", e.g. '" + near + "'") + ")");
}

int parseDomain(const Tag& t, const std::string& attr, const SlidingBeam2D& beam) {
  const std::string v = t.str(attr);
  const int d = beam.domainIndex(v);
  if (d >= 0) return d;
  std::vector<std::string> names;
  for (int i = 0; i < beam.numDomains(); ++i) names.push_back(beam.domain(i).name);
  const std::string near = nearestName(v, names);
  t.fail(attr, "slidingBeam '" + beam.name() + "' has no domain '" + v + "'" +
                   (near.empty() ? "" : " (did you mean '" + near + "'?)"));
}

double readXi(const Tag& t, const Beam2D& beam, bool nodeRequired, const std::string& suffix) {
  double xi;
  std::string attr = "xi" + suffix;
  const std::string at = "at" + suffix;
  if (t.has(at)) {
    const auto* sb = dynamic_cast<const SlidingBeam2D*>(&beam);
    if (!sb) t.fail(at, "boundaries exist on slidingBeam only; use " + attr);
    if (t.has(attr)) t.fail(at, "give either " + attr + " or " + at + ", not both");
    xi = sb->boundaryXi(parseBoundary(t, at, *sb));
    attr = at;
  } else {
    xi = t.number(attr);
  }
  const double tol = 1e-9 * std::max(1.0, beam.xiEnd() - beam.xiBegin());
  if (xi < beam.xiBegin() - tol || xi > beam.xiEnd() + tol) {
    std::ostringstream os;
    os << "xi = " << xi << " is outside the beam [" << beam.xiBegin() << ", " << beam.xiEnd() << "]";
    t.fail(attr, os.str());
  }
  xi = std::min(std::max(xi, beam.xiBegin()), beam.xiEnd());
  if (nodeRequired && beam.nodeAt(xi) < 0) {
    std::ostringstream os;
    os << "xi = " << xi << " is not a node of " << beam.typeName() << " '" << beam.name() << "'";
    t.fail(attr, os.str());
  }
  return xi;
}

}  // namespace slidebeam
