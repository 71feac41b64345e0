#include "constraints/prismatic_guide.h"

#include <sstream>

#include <cmath>

#include "constraints/constraint_row.h"
#include "core/errors.h"
#include "output/drawing.h"

namespace slidebeam {

namespace {

// The tie X_k − X_end = 0 that replaces the opening section while the outside is empty;
// local layout (X_k, X_end, λ).
struct TieRow {
  template <class S>
  void operator()(const S* x, double, S& C, S* dC) const {
    C = x[0] - x[1];
    dC[0] = 1.0 + 0.0 * x[0];
    dC[1] = -1.0 + 0.0 * x[0];
  }
};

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
  if (!beam.alive(domain))
    throw InputError(who + ": the guided domain '" + beam.domain(domain).name + "' has no elements");
  k_ = domain == 0 ? 1 : beam.numDomains() - 1;
  outside_ = domain == 0 ? 1 : beam.numDomains() - 2;
  beam.setBoundaryFree(k_, who);
  if (outside_ == 0 || outside_ == beam.numDomains() - 1) beam.setMortal(outside_, who);
  // One transverse multiplier per beam node (those outside the guided domain switched
  // off), the opening's axial row (or the tie), the rotation row.
  mult0_ = dofs.addMultipliers(beam.numNodes() + 2, this);
  activateRows(dofs);
}

void PrismaticGuide::activateRows(DofMap& dofs) const {
  const auto& D = beam_.domain(domain_);
  const int a = beam_.element(D.firstElement).a, b = beam_.element(D.firstElement + D.numElements - 1).b;
  for (int j = 0; j < beam_.numNodes(); ++j) dofs.setMultiplierActive(mult0_ + j, j >= a && j <= b);
  dofs.setMultiplierActive(mult0_ + beam_.numNodes() + 1, opt_.fixRotation && outsideAlive());
}

void PrismaticGuide::bind(const DofMap& dofs, SparseAssembler& pattern) {
  frame_.resolve(dofs);
  stateSize_ = dofs.size();
  const auto& D = beam_.domain(domain_);
  nodes_.clear();
  for (int e = D.firstElement; e < D.firstElement + D.numElements; ++e) {
    if (e == D.firstElement) nodes_.push_back(beam_.element(e).a);
    nodes_.push_back(beam_.element(e).b);
  }
  openingNode_ = beam_.boundaryNode(k_);
  for (std::size_t i = 0; i < nodes_.size(); ++i)
    if (nodes_[i] == openingNode_) openingRow_ = static_cast<int>(i);
  trans_.clear();
  transBlocks_.clear();
  for (int node : nodes_) {
    trans_.push_back(PointOnFrame::make(beam_, node, domain_, frame_, dofs.multIndex(mult0_ + node)));
    transBlocks_.push_back(pattern.addBlock(trans_.back().idx, shapeFor(frame_)));
  }
  const int axialMult = dofs.multIndex(mult0_ + beam_.numNodes());
  if (!outsideAlive()) {
    tie_ = {beam_.boundaryIndex(k_), beam_.boundaryIndex(beam_.outerBoundaryOf(outside_)), axialMult};
    tieBlock_ = pattern.addBlock(tie_, SparseAssembler::Shape::Arrow);
    return;
  }
  axial_ = PointOnFrame::make(beam_, openingNode_, domain_, frame_, axialMult);
  axialBlock_ = pattern.addBlock(axial_.idx, shapeFor(frame_));
  if (opt_.fixRotation) {
    rot_ = PointOnFrame::make(beam_, openingNode_, domain_, frame_, dofs.multIndex(mult0_ + beam_.numNodes() + 1));
    rotBlock_ = pattern.addBlock(rot_.idx, shapeFor(frame_));
  }
  if (opt_.openingTerm) term_.bind(beam_, beam_.boundaryXi(k_), trans_[openingRow_].idx[8], frame_, pattern);
}

void PrismaticGuide::addResidual(const Eval& e, double* r) const {
  const FrameOffset o = frame_.offsetAt(e.t);
  for (const auto& p : trans_)
    rowResidual<PointOnFrame::N>(PointOnFrameRow{p, frame_, FrameRowKind::Transverse, o}, p.idx.data(), e, r);
  if (!outsideAlive()) {
    rowResidual<3>(TieRow{}, tie_.data(), e, r);
    return;
  }
  rowResidual<PointOnFrame::N>(PointOnFrameRow{axial_, frame_, FrameRowKind::Axial, o}, axial_.idx.data(), e, r);
  if (opt_.fixRotation)
    rowResidual<PointOnFrame::N>(PointOnFrameRow{rot_, frame_, FrameRowKind::Rotation, o}, rot_.idx.data(), e, r);
  if (opt_.openingTerm) term_.addResidual(e, r);
}

void PrismaticGuide::addJacobian(const Eval& e, const JacobianCoefficients& c, SparseAssembler& J) const {
  const FrameOffset o = frame_.offsetAt(e.t);
  for (std::size_t i = 0; i < trans_.size(); ++i)
    rowJacobian<PointOnFrame::N>(PointOnFrameRow{trans_[i], frame_, FrameRowKind::Transverse, o}, trans_[i].idx.data(),
                                 e, c, transBlocks_[i], J);
  if (!outsideAlive()) {
    rowJacobian<3>(TieRow{}, tie_.data(), e, c, tieBlock_, J);
    return;
  }
  rowJacobian<PointOnFrame::N>(PointOnFrameRow{axial_, frame_, FrameRowKind::Axial, o}, axial_.idx.data(), e, c,
                               axialBlock_, J);
  if (opt_.fixRotation)
    rowJacobian<PointOnFrame::N>(PointOnFrameRow{rot_, frame_, FrameRowKind::Rotation, o}, rot_.idx.data(), e, c,
                                 rotBlock_, J);
  if (opt_.openingTerm) term_.addJacobian(e, c, J);
}

double PrismaticGuide::normalForce(const Eval& e) const {
  double s = 0;
  for (const auto& p : trans_) s += e.z[p.idx[8]];
  return s;
}

double PrismaticGuide::openingTermForce(const Eval& e) const {
  return opt_.openingTerm && outsideAlive() ? term_.force(e) : 0.0;
}

std::string PrismaticGuide::multiplierLabel(int i) const {
  const int nt = beam_.numNodes();
  if (i < nt) return "prismaticGuide '" + name() + "' transverse multiplier at node " + std::to_string(i);
  if (i == nt)
    return "prismaticGuide '" + name() + "' " + (outsideAlive() ? "axial multiplier at the opening" : "tie multiplier");
  return "prismaticGuide '" + name() + "' rotation multiplier at the opening";
}

void PrismaticGuide::draw(const Eval& e, Drawing& d) const {
  const auto [ox, oy, ang] = framePoseAt(frame_, e);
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

std::vector<std::string> PrismaticGuide::reactionFields() const {
  return {"lambda_axial", "lambda_opening", "normal_force", "opening_term"};
}

double PrismaticGuide::reaction(int id, const Eval& e, const double*) const {
  switch (id) {
    case 0: return lambdaAxial(e);
    case 1: return lambdaOpening(e);
    case 2: return normalForce(e);
    default: return openingTermForce(e);
  }
}

namespace {

// C of one row at the state of e (double precision).
double rowValue(const PointOnFrame& p, const FrameSpec& f, FrameRowKind kind, const Eval& e) {
  double x[PointOnFrame::N - 1], dC[PointOnFrame::N - 1], C = 0;
  for (int i = 0; i < PointOnFrame::N - 1; ++i) x[i] = p.idx[i] >= 0 ? e.z[p.idx[i]] : 0.0;
  kernels::pointOnFrameRow(p, f, f.offsetAt(e.t), kind, x, C, dC);
  return C;
}

}  // namespace

void PrismaticGuide::checkInitial(const Eval& e) const {
  const double tol = 1e-9 * std::max(1.0, beam_.xiEnd() - beam_.xiBegin());
  for (std::size_t i = 0; i < trans_.size(); ++i) {
    const double off = rowValue(trans_[i], frame_, FrameRowKind::Transverse, e);
    if (std::abs(off) > tol) {
      std::ostringstream os;
      os.precision(6);
      os << "prismaticGuide '" << name() << "': node " << nodes_[i] << " of slidingBeam '" << beam_.name() << "' is "
         << off << " m off the guide's line at the start; align the guide (opening, direction) with the "
         << "beam's guided part";
      throw InputError(os.str());
    }
  }
  if (opt_.fixRotation && outsideAlive()) {
    const double off = rowValue(rot_, frame_, FrameRowKind::Rotation, e);
    if (std::abs(off) > 1e-9) {
      std::ostringstream os;
      os << "prismaticGuide '" << name() << "': the beam's angle at the opening differs from the guide's by " << off
         << " rad at the start (fixRotation)";
      throw InputError(os.str());
    }
  }
}

}  // namespace slidebeam
