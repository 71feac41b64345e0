#include "constraints/marker.h"

#include "core/errors.h"
#include "elements/beam_ge2d.h"
#include "elements/rigid_body2d.h"
#include "elements/sliding_beam2d.h"

namespace slidebeam {

MarkerSpec MarkerSpec::ground(double x, double y, double angle) {
  MarkerSpec m;
  m.lx = x;
  m.ly = y;
  m.la = angle;
  m.label = "ground";
  return m;
}

MarkerSpec MarkerSpec::body(const RigidBody2D& b, double lx, double ly, double la) {
  MarkerSpec m;
  m.kind = Kind::Body;
  m.lx = lx;
  m.ly = ly;
  m.la = la;
  for (int c = 0; c < 3; ++c) m.coords[c] = b.coord(c);
  m.label = "rigidBody '" + b.name() + "'";
  return m;
}

MarkerSpec MarkerSpec::beamNode(const Beam2D& beam, double xi, double lx, double ly, double la) {
  const int n = beam.nodeAt(xi);
  require(n >= 0, "MarkerSpec::beamNode: xi is not a node");
  MarkerSpec m;
  m.lx = lx;
  m.ly = ly;
  m.la = la;
  for (int c = 0; c < 3; ++c) m.coords[c] = beam.coord(n, c);
  m.label = beam.kind() + " '" + beam.name() + "' node " + std::to_string(n);
  if (const auto* sb = dynamic_cast<const SlidingBeam2D*>(&beam)) {
    m.kind = Kind::SlidingNode;
    const int d = n == 0 ? 0 : beam.element(n - 1).domain;
    const auto& D = sb->domain(d);
    m.w = (beam.node(n).xi - D.xi0) / (D.xi1 - D.xi0);
    m.coords[3] = sb->boundaryCoord(d + 1);
    m.coords[4] = sb->boundaryCoord(d);
    m.ox = sb->origin()[0];
    m.oy = sb->origin()[1];
    const auto e1 = sb->toGlobal(1.0, 0.0);
    m.beta = std::atan2(e1[1], e1[0]);
  } else {
    const auto& ge = dynamic_cast<const BeamGE2D&>(beam);
    m.kind = Kind::GeNode;
    m.rx = ge.referencePosition(n)[0];
    m.ry = ge.referencePosition(n)[1];
    m.beta = ge.elementAngle(n < ge.numElements() ? n : n - 1);
  }
  return m;
}

void MarkerSpec::resolve(const DofMap& dofs) {
  for (int i = 0; i < 5; ++i) idx[i] = coords[i] >= 0 ? dofs.index(coords[i]) : -1;
  if (kind == Kind::SlidingNode) {
    // Forces at a node whose material point is an unknown would need the concentrated-
    // load term of formulation.md §3; joints and springs attach to material points only
    // (a fixed or kinematic boundary, or a node of a domain whose boundaries are).
    const bool freeA = w != 0.0 && !dofs.isDriven(coords[3]);
    const bool freeB = w != 1.0 && !dofs.isDriven(coords[4]);
    if (freeA || freeB)
      throw InputError(label + ": a marker at a sliding-beam node whose material point is an unknown "
                       "(a free domain boundary) is not supported; use a MovingSupport there");
  }
}

}  // namespace slidebeam
