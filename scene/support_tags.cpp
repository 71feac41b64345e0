// Scene tags of supports and guides of sliding beams: <section>, <movingSupport>, <prismaticGuide>.
#include "scene/tag_families.h"

#include <cmath>
#include <sstream>

#include "constraints/moving_support.h"
#include "constraints/prismatic_guide.h"
#include "core/errors.h"
#include "elements/rigid_body2d.h"
#include "elements/sliding_beam2d.h"
#include "scene/attributes.h"

namespace slidebeam {
namespace {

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
    t.fail("at", "'" + t.str("at") +
                     "' is an outer boundary: a spatially fixed section would make it depend on "
                     "the deformation, which the formulation does not allow (docs/theory.md §T-4); hold a material end "
                     "with <movingSupport> or <fix> instead");
  b.model().add<MovingSupport>(name, beam, beam.boundaryXi(k), sectionFrame(beam, t.number("x")),
                               MovingSupport::Options{});
}

void movingSupportTag(const Tag& t, SceneBuilder& b) {
  const std::string name = b.newName(t);
  auto& beam = b.ref<SlidingBeam2D>(t, "beam", "slidingBeam");
  const double xi = readXi(t, beam, true);
  const auto e1 = beam.toGlobal(1.0, 0.0);
  const auto p = t.vector("point", 2);
  FrameSpec f = FrameSpec::ground(p[0], p[1], t.number("angle", t.has("body") ? 0.0 : std::atan2(e1[1], e1[0])));
  f.gx = t.timeFunction("x");
  f.gy = t.timeFunction("y");
  mountOnBody(t, b, f);
  MovingSupport::Options opt;
  opt.axial = t.flag("axial", true);
  opt.transverse = t.flag("transverse", true);
  opt.rotation = t.flag("rotation", false);
  if (t.has("supplyRate")) opt.supplyRate = t.number("supplyRate");
  opt.reactionTerm = t.flag("reactionTerm", true);
  b.model().add(std::make_unique<MovingSupport>(name, beam, xi, f, opt, b.dofs()));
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
  FrameSpec f = FrameSpec::ground(o[0], o[1], std::atan2(dir[1], dir[0]));
  mountOnBody(t, b, f);
  b.model().add(std::make_unique<PrismaticGuide>(name, beam, d, f, opt, b.dofs()));
}

// Marker <suffix>: on body<suffix>, on a beam node (beam<suffix> with xi<suffix> or
// at<suffix>), or on ground; point<suffix> and angle<suffix> in the parent frame.

}  // namespace

void registerSupportTags(TagRegistry& r) {
  r.add("section", sectionTag);
  r.add("movingSupport", movingSupportTag);
  r.add("prismaticGuide", guideTag);
}

}  // namespace slidebeam
