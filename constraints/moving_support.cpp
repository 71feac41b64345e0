#include "constraints/moving_support.h"

#include <array>
#include <cmath>
#include <limits>
#include <utility>

#include "constraints/constraint_row.h"
#include "core/errors.h"
#include "output/drawing.h"

namespace slidebeam {
namespace {

// p(t) = c0 + cx gx(t) + cy gy(t) + ca gangle(t): the coordinate that a ground frame's
// row fixes (T-24a), from the frame's motion functions (any may be absent).
class FrameRowMotion final : public TimeFunction {
 public:
  FrameRowMotion(double c0, std::array<std::pair<double, TimeFunctionPtr>, 3> terms)
      : c0_(c0), terms_(std::move(terms)) {}
  TimeValue eval(double t) const override {
    TimeValue v{c0_, 0, 0};
    for (const auto& [c, f] : terms_)
      if (f && c != 0.0) {
        const TimeValue fv = f->eval(t);
        v.p += c * fv.p;
        v.v += c * fv.v;
        v.a += c * fv.a;
      }
    return v;
  }
  double value(double t) const override {
    double p = c0_;
    for (const auto& [c, f] : terms_)
      if (f && c != 0.0) p += c * f->value(t);
    return p;
  }

 private:
  double c0_;
  std::array<std::pair<double, TimeFunctionPtr>, 3> terms_;
};

}  // namespace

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

// (T-24a). Decided here, not in the constructor: a guide built later may make the end's
// domain mortal.
void MovingSupport::prepare(DofMap& dofs) {
  const int n = static_cast<int>(rows_.size());
  eliminated_.assign(n, -1);
  eliminatedSlope_.assign(n, 0.0);
  multiplierRows_ = n;
  const bool endNode = node_ == 0 || node_ == beam_.numNodes() - 1;
  const bool numberKept = k_ < 0 || (endNode && !beam_.mortal(domain_));
  if (frame_.onBody() || !numberKept) return;
  const auto P0 = beam_.origin();
  const auto e1 = beam_.toGlobal(1.0, 0.0);
  const double cb = e1[0], sb = e1[1], beta = std::atan2(sb, cb);
  const double al = frame_.angle - beta;  // the frame's axis in the beam frame
  const std::string who = "movingSupport '" + name() + "'";
  for (int r = 0; r < n; ++r) {
    TimeFunctionPtr f;
    if (rows_[r] == FrameRowKind::Rotation) {
      // β + θ − α(t) = 0: θ = α(t) − β.
      f = std::make_shared<FrameRowMotion>(al, std::array<std::pair<double, TimeFunctionPtr>, 3>{
                                                   {{0.0, nullptr}, {0.0, nullptr}, {1.0, frame_.gangle}}});
      eliminated_[r] = beam_.coord(node_, 2);
      eliminatedSlope_[r] = 1.0;
    } else {
      // The row's direction in the beam frame, (e0, e1) of point_on_frame.h: it fixes ũ2
      // alone when e0 vanishes (to round-off of the two angles) in a frame that does not
      // turn; then e1 (ũ2 − ob1(t)) = 0 with ob1 the frame origin's e2-component.
      const bool ax = rows_[r] == FrameRowKind::Axial;
      const double c0 = ax ? std::cos(al) : -std::sin(al), c1 = ax ? std::sin(al) : std::cos(al);
      if (frame_.gangle || std::abs(c0) > 1e-14 || term_) continue;
      const double ob1 = -sb * (frame_.lx - P0[0]) + cb * (frame_.ly - P0[1]);
      f = std::make_shared<FrameRowMotion>(
          ob1, std::array<std::pair<double, TimeFunctionPtr>, 3>{{{-sb, frame_.gx}, {cb, frame_.gy}, {0.0, nullptr}}});
      eliminated_[r] = beam_.coord(node_, 1);
      eliminatedSlope_[r] = c1 > 0 ? 1.0 : -1.0;
    }
    dofs.drive(eliminated_[r], f, who);
    dofs.setMultiplierActive(mult0_ + r, false);
    --multiplierRows_;
  }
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
  eliminatedIndex_.assign(rows_.size(), -1);
  for (std::size_t r = 0; r < rows_.size(); ++r) {
    pts_.push_back(PointOnFrame::make(beam_, node_, domain_, frame_, dofs.multIndex(mult0_ + static_cast<int>(r))));
    if (eliminated_[r] >= 0) {
      eliminatedIndex_[r] = dofs.index(eliminated_[r]);
      blocks_.push_back(BlockId{});
      continue;
    }
    blocks_.push_back(pattern.addBlock(pts_.back().idx, shapeFor(frame_)));
    if (term_ && rows_[r] == FrameRowKind::Transverse)
      reaction_.bind(beam_, beam_.node(node_).xi, pts_.back().idx[8], frame_, pattern);
  }
}

void MovingSupport::addResidual(const Eval& e, double* r) const {
  if (multiplierRows_ == 0) return;  // no row left (term_ needs the transverse multiplier)
  const FrameOffset o = frame_.offsetAt(e.t);
  for (std::size_t k = 0; k < rows_.size(); ++k)
    if (eliminated_[k] < 0)
      rowResidual<PointOnFrame::N>(PointOnFrameRow{pts_[k], frame_, rows_[k], o}, pts_[k].idx.data(), e, r);
  if (term_) reaction_.addResidual(e, r);
}

void MovingSupport::addJacobian(const Eval& e, const JacobianCoefficients& c, SparseAssembler& J) const {
  if (multiplierRows_ == 0) return;
  const FrameOffset o = frame_.offsetAt(e.t);
  for (std::size_t k = 0; k < rows_.size(); ++k)
    if (eliminated_[k] < 0)
      rowJacobian<PointOnFrame::N>(PointOnFrameRow{pts_[k], frame_, rows_[k], o}, pts_[k].idx.data(), e, c, blocks_[k],
                                   J);
  if (term_) reaction_.addJacobian(e, c, J);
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

double MovingSupport::reaction(int id, const Eval& e, const double* residual) const {
  // An eliminated row: r_j + (∂C/∂q_j) λ = 0 would hold with the multiplier, (T-29).
  if (eliminated_.at(id) >= 0) return -residual[eliminatedIndex_[id]] / eliminatedSlope_[id];
  return e.z[pts_[id].idx[8]];
}

FrameSpec sectionFrame(const SlidingBeam2D& beam, double x) {
  const auto e1 = beam.toGlobal(1.0, 0.0);
  const auto o = beam.origin();
  return FrameSpec::ground(o[0] + x * e1[0], o[1] + x * e1[1], std::atan2(e1[1], e1[0]));
}

}  // namespace slidebeam
