#include "constraints/moving_support.h"

#include <cmath>
#include <limits>

#include "constraints/constraint_row.h"
#include "core/errors.h"
#include "output/drawing.h"

namespace slidebeam {

MovingSupport::MovingSupport(std::string name, SlidingBeam2D& beam, double xi, FrameSpec frame, Options opt,
                             DofMap& dofs)
    : Component(std::move(name)), beam_(beam), frame_(std::move(frame)) {
  const std::string who = "movingSupport '" + this->name() + "'";
  node_ = beam.nodeAt(xi);
  if (node_ < 0)
    throw InputError(who + ": xi=" + std::to_string(xi) + " is not a node of slidingBeam '" + beam.name() + "'");
  if (opt.axial) rows_.push_back(FrameRowKind::Axial);
  if (opt.transverse) rows_.push_back(FrameRowKind::Transverse);
  if (opt.rotation) rows_.push_back(FrameRowKind::Rotation);
  if (rows_.empty()) throw InputError(who + ": no direction is constrained (axial, transverse and rotation all off)");
  int k = -1;
  for (int b = 0; b < beam.numBoundaries(); ++b)
    if (beam.boundaryNode(b) == node_) k = b;
  if (opt.supplyRate) {
    if (k < 0) throw InputError(who + ": supplyRate needs the support at a domain boundary");
    beam.setBoundaryKinematic(k, std::make_shared<LinearFunction>(beam.initialX(k), -*opt.supplyRate), who);
  } else if (opt.axial && k > 0 && k < beam.numDomains()) {
    beam.setBoundaryFree(k, who);
    term_ = opt.transverse && opt.reactionTerm;
  }
  k_ = k;
  if (k < 0) beam.pinMesh(who + " at an interior node");
  domain_ = node_ == 0 ? 0 : beam.element(node_ - 1).domain;
  mult0_ = dofs.addMultipliers(static_cast<int>(rows_.size()), this);
}

void MovingSupport::bind(const DofMap& dofs, SparseAssembler& pattern) {
  frame_.resolve(dofs);
  // At a domain boundary the node follows the boundary through re-referencing (§T-14.1).
  if (k_ >= 0) {
    node_ = beam_.boundaryNode(k_);
    domain_ = node_ == 0 ? 0 : beam_.element(node_ - 1).domain;
  }
  pts_.clear();
  blocks_.clear();
  for (std::size_t r = 0; r < rows_.size(); ++r) {
    pts_.push_back(PointOnFrame::make(beam_, node_, domain_, frame_, dofs.multIndex(mult0_ + static_cast<int>(r))));
    blocks_.push_back(pattern.addBlock(pts_.back().idx, shapeFor(frame_)));
    if (term_ && rows_[r] == FrameRowKind::Transverse)
      reaction_.bind(beam_, beam_.node(node_).xi, pts_.back().idx[8], frame_, pattern);
  }
}

void MovingSupport::addResidual(const Eval& e, double* r) const {
  const FrameOffset o = frame_.offsetAt(e.t);
  for (std::size_t k = 0; k < rows_.size(); ++k)
    rowResidual<PointOnFrame::N>(PointOnFrameRow{pts_[k], frame_, rows_[k], o}, pts_[k].idx.data(), e, r);
  if (term_) reaction_.addResidual(e, r);
}

void MovingSupport::addJacobian(const Eval& e, const JacobianCoefficients& c, SparseAssembler& J) const {
  const FrameOffset o = frame_.offsetAt(e.t);
  for (std::size_t k = 0; k < rows_.size(); ++k)
    rowJacobian<PointOnFrame::N>(PointOnFrameRow{pts_[k], frame_, rows_[k], o}, pts_[k].idx.data(), e, c, blocks_[k],
                                 J);
  if (term_) reaction_.addJacobian(e, c, J);
}

std::optional<double> MovingSupport::lambda(FrameRowKind row, const Eval& e) const {
  for (std::size_t k = 0; k < rows_.size(); ++k)
    if (rows_[k] == row) return e.z[pts_[k].idx[8]];
  return std::nullopt;
}

std::string MovingSupport::multiplierLabel(int i) const {
  static const char* n[3] = {"axial", "transverse", "rotation"};
  return "movingSupport '" + name() + "' " + n[static_cast<int>(rows_.at(i))] + " multiplier";
}

void MovingSupport::draw(const Eval& e, Drawing& d) const {
  const auto [ox, oy, ang] = framePoseAt(frame_, e);
  // A small triangle under the support point, pointing at it.
  const double s = 0.02 * std::max(1e-3, beam_.xiEnd() - beam_.xiBegin());
  const double nx = -std::sin(ang), ny = std::cos(ang), tx = std::cos(ang), ty = std::sin(ang);
  const int p0 = d.addPoint(ox, oy);
  const int p1 = d.addPoint(ox - s * nx + s * tx, oy - s * ny + s * ty);
  const int p2 = d.addPoint(ox - s * nx - s * tx, oy - s * ny - s * ty);
  d.addCell(Drawing::CellType::Polygon, {p0, p1, p2});
}

// The active rows only: a row the support does not have would be an empty column.
std::vector<std::string> MovingSupport::reactionFields() const {
  static const char* names[3] = {"lambda_axial", "lambda_transverse", "lambda_rotation"};
  std::vector<std::string> f;
  for (FrameRowKind k : rows_) f.push_back(names[static_cast<int>(k)]);
  return f;
}

double MovingSupport::reaction(int id, const Eval& e, const double*) const {
  return lambda(rows_.at(id), e).value_or(std::numeric_limits<double>::quiet_NaN());
}

FrameSpec sectionFrame(const SlidingBeam2D& beam, double x) {
  const auto e1 = beam.toGlobal(1.0, 0.0);
  const auto o = beam.origin();
  return FrameSpec::ground(o[0] + x * e1[0], o[1] + x * e1[1], std::atan2(e1[1], e1[0]));
}

}  // namespace slidebeam
