#include "elements/beam_point.h"

#include <cmath>

#include "core/errors.h"

namespace slidebeam {

BeamPoint BeamPoint::at(const Beam2D& beam, double xi) {
  require(xi >= beam.xiBegin() - 1e-12 && xi <= beam.xiEnd() + 1e-12, "BeamPoint::at: xi outside the beam");
  BeamPoint P;
  P.xi = xi;
  const int node = beam.nodeAt(xi);
  if (node >= 0) {
    P.eL = std::max(0, node - 1);
    P.eR = std::min(beam.numElements() - 1, node);
    if (node == 0) P.eL = 0;
  } else {
    P.eL = P.eR = beam.elementAt(xi);
  }
  const auto& L = beam.element(P.eL);
  const auto& R = beam.element(P.eR);
  P.s = node >= 0 ? (node == L.b ? 1.0 : 0.0) : (xi - beam.node(L.a).xi) / L.h;
  P.hL = L.h;
  P.hR = R.h;
  P.stL = beam.stretch(P.eL);
  P.stR = beam.stretch(P.eR);
  const int nodes[4] = {L.a, L.b, R.a, R.b};
  for (int k = 0; k < 4; ++k)
    for (int c = 0; c < 3; ++c) P.idx[3 * k + c] = beam.index(nodes[k], c);
  P.idx[12] = P.stL.ia;
  P.idx[13] = P.stL.ib;
  P.idx[14] = P.stR.ia;
  P.idx[15] = P.stR.ib;
  return P;
}

}  // namespace slidebeam
