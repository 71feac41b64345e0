#include "constraints/prismatic_guide.h"

#include <cmath>

#include "constraints/constraint_row.h"
#include "core/drawing.h"
#include "core/errors.h"

namespace slidebeam {
namespace {

// Opening term: r_{X_k} += F0·Ū' ∂X(ξ_k)/∂X, F0 = −λ_k n (beam frame), loc = (BeamPoint, λ_k).
template <class S>
void openingTerm(const BeamPoint& P, const double* nb, const S* loc, S* r) {
  S U[3], dU[3], dX[2];
  kernels::beamPointKinematics(P, loc, U, dU, dX);
  const S& lam = loc[BeamPoint::N];
  const S g = -lam * (nb[0] * dU[0] + nb[1] * dU[1]);
  r[12] += g * dX[0];
  r[13] += g * dX[1];
}

}  // namespace

PrismaticGuide::PrismaticGuide(std::string name, SlidingBeam2D& beam, int domain, FrameSpec frame, Options opt,
                               DofMap& dofs)
    : Component(std::move(name)), beam_(beam), domain_(domain), frame_(std::move(frame)), opt_(opt) {
  const std::string who = "prismaticGuide '" + this->name() + "'";
  if (beam.numDomains() < 2)
    throw InputError(who + ": the beam needs at least two domains (inside and outside the guide)");
  if (domain != 0 && domain != beam.numDomains() - 1)
    throw InputError(who + ": the guided domain '" + beam.domain(domain).name +
                     "' must be the first or the last domain of slidingBeam '" + beam.name() + "'");
  if (frame_.gangle && opt_.openingTerm)
    throw InputError(who + ": the opening term needs a guide direction fixed in its frame; "
                     "a time-varying ground angle is not supported (mount the guide on a body)");
  k_ = domain == 0 ? 1 : beam.numDomains() - 1;
  beam.setBoundaryFree(k_, who);
  openingNode_ = beam.boundaryNode(k_);
  const auto& D = beam.domain(domain);
  for (int e = D.firstElement; e < D.firstElement + D.numElements; ++e) {
    if (e == D.firstElement) nodes_.push_back(beam.element(e).a);
    nodes_.push_back(beam.element(e).b);
  }
  for (std::size_t i = 0; i < nodes_.size(); ++i)
    if (nodes_[i] == openingNode_) openingRow_ = static_cast<int>(i);
  const int nm = static_cast<int>(nodes_.size()) + 1 + (opt.fixRotation ? 1 : 0);
  mult0_ = dofs.addMultipliers(nm, this);
}

void PrismaticGuide::bind(const DofMap& dofs, SparseAssembler& pattern) {
  trans_.clear();
  transBlocks_.clear();
  int m = mult0_;
  for (int node : nodes_) {
    trans_.push_back(PointOnFrame::make(beam_, node, domain_, frame_, dofs.multIndex(m++)));
    transBlocks_.push_back(pattern.addBlock(trans_.back().idx, shapeFor(frame_)));
  }
  axial_ = PointOnFrame::make(beam_, openingNode_, domain_, frame_, dofs.multIndex(m++));
  axialBlock_ = pattern.addBlock(axial_.idx, shapeFor(frame_));
  if (opt_.fixRotation) {
    rot_ = PointOnFrame::make(beam_, openingNode_, domain_, frame_, dofs.multIndex(m++));
    rotBlock_ = pattern.addBlock(rot_.idx, shapeFor(frame_));
  }
  // Guide normal in the beam frame (ground frames; body frames: see addResidual).
  const auto ab = beam_.toBeamFrame(std::cos(frame_.angle), std::sin(frame_.angle));
  nb_[0] = -ab[1];
  nb_[1] = ab[0];
  opening_ = BeamPoint::at(beam_, beam_.boundaryXi(k_));
  for (int i = 0; i < BeamPoint::N; ++i) termIdx_[i] = opening_.idx[i];
  termIdx_[BeamPoint::N] = trans_[openingRow_].idx[8];
  if (opt_.openingTerm) termBlock_ = pattern.addBlock(termIdx_);
}

void PrismaticGuide::addResidual(const Eval& e, double* r) const {
  for (const auto& p : trans_) rowResidual<PointOnFrame::N>(PointOnFrameRow{p, frame_, FrameRowKind::Transverse}, p.idx.data(), e, r);
  rowResidual<PointOnFrame::N>(PointOnFrameRow{axial_, frame_, FrameRowKind::Axial}, axial_.idx.data(), e, r);
  if (opt_.fixRotation)
    rowResidual<PointOnFrame::N>(PointOnFrameRow{rot_, frame_, FrameRowKind::Rotation}, rot_.idx.data(), e, r);
  if (opt_.openingTerm) {
    double loc[NT], re[NT] = {0};
    for (int i = 0; i < NT; ++i) loc[i] = termIdx_[i] >= 0 ? e.z[termIdx_[i]] : 0.0;
    openingTerm(opening_, nb_, loc, re);
    for (int i = 0; i < NT; ++i)
      if (termIdx_[i] >= 0) r[termIdx_[i]] += re[i];
  }
}

void PrismaticGuide::addJacobian(const Eval& e, const JacobianCoefficients& c, SparseAssembler& J) const {
  for (std::size_t i = 0; i < trans_.size(); ++i)
    rowJacobian<PointOnFrame::N>(PointOnFrameRow{trans_[i], frame_, FrameRowKind::Transverse}, trans_[i].idx.data(), e,
                                 c, transBlocks_[i], J);
  rowJacobian<PointOnFrame::N>(PointOnFrameRow{axial_, frame_, FrameRowKind::Axial}, axial_.idx.data(), e, c,
                               axialBlock_, J);
  if (opt_.fixRotation)
    rowJacobian<PointOnFrame::N>(PointOnFrameRow{rot_, frame_, FrameRowKind::Rotation}, rot_.idx.data(), e, c,
                                 rotBlock_, J);
  if (opt_.openingTerm && c.k != 0.0) {
    double loc[NT], zero[NT] = {0}, Je[NT * NT];
    for (int i = 0; i < NT; ++i) loc[i] = termIdx_[i] >= 0 ? e.z[termIdx_[i]] : 0.0;
    localJacobian<NT>(loc, zero, zero, c, [&](const auto* q, const auto*, const auto*, auto* r) {
      openingTerm(opening_, nb_, q, r);
    }, Je);
    J.add(termBlock_, Je);
  }
}

double PrismaticGuide::normalForce(const Eval& e) const {
  double s = 0;
  for (const auto& p : trans_) s += e.z[p.idx[8]];
  return s;
}

double PrismaticGuide::openingTermForce(const Eval& e) const {
  if (!opt_.openingTerm) return 0.0;
  double loc[NT], re[NT] = {0};
  for (int i = 0; i < NT; ++i) loc[i] = termIdx_[i] >= 0 ? e.z[termIdx_[i]] : 0.0;
  openingTerm(opening_, nb_, loc, re);
  return re[12] + re[13];
}

std::string PrismaticGuide::multiplierLabel(int i) const {
  const int nt = static_cast<int>(nodes_.size());
  if (i < nt) return "prismaticGuide '" + name() + "' transverse multiplier at node " + std::to_string(nodes_[i]);
  if (i == nt) return "prismaticGuide '" + name() + "' axial multiplier at the opening";
  return "prismaticGuide '" + name() + "' rotation multiplier at the opening";
}

void PrismaticGuide::draw(const Eval& e, Drawing& d) const {
  double qb[3] = {0, 0, 0};
  for (int c = 0; c < 3; ++c)
    if (frame_.body[c] >= 0) qb[c] = e.z[frame_.body[c]];
  double ox, oy, ang;
  kernels::framePose(frame_, qb, e.t, ox, oy, ang);
  // A sleeve: two lines parallel to the axis, from the opening back over the inside length.
  const double len = std::abs(beam_.domainLength(domain_, e)) + 0.0;
  const double dx = std::cos(ang), dy = std::sin(ang), nx = -dy, ny = dx;
  const double half = 0.01 * std::max(1e-3, beam_.xiEnd() - beam_.xiBegin());
  const double back = domain_ == 0 ? -1.0 : 1.0;  // the inside lies behind the opening
  for (double side : {-1.0, 1.0}) {
    const int a = d.addPoint(ox + side * half * nx, oy + side * half * ny);
    const int b = d.addPoint(ox + back * len * dx + side * half * nx, oy + back * len * dy + side * half * ny);
    d.addCell(Drawing::CellType::Line, {a, b});
  }
}

}  // namespace slidebeam
