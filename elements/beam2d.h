// Common part of the planar beams: nodes on a parameter coordinate ξ [m], each with the
// coordinates (u1, u2, θ), two-node elements, initial fields, field interpolation and
// drawing. BeamGE2D (material ξ = X, general plane geometry) and SlidingBeam2D
// (stretched ξ over variable domains) derive from it.
#pragma once
#include <array>
#include <memory>
#include <vector>

#include "core/component.h"
#include "core/expression.h"
#include "core/marker.h"
#include "elements/beam_section.h"

namespace slidebeam {

class Beam2D : public Component, public Attachable {
 public:
  struct Node {
    double xi;      ///< parameter coordinate [m]
    CoordId coord;  ///< id of u1; u2 and θ follow
  };
  struct Element {
    int a, b;    ///< node numbers
    double h;    ///< ξ-length [m]
    int domain;  ///< domain number (0 for BeamGE2D)
  };
  /// Beam fields at one ξ: displacement and rotation (beam frame for SlidingBeam2D,
  /// global for BeamGE2D), material coordinate X [m], global position (x, y) [m].
  struct Field {
    double u1 = 0, u2 = 0, theta = 0, X = 0, x = 0, y = 0;
  };
  /// Stretch data of an element for loads per reference length: the element's material
  /// length is (z[ia] − z[ib])·h/l0 when ia ≥ 0; ia < 0 means a fixed material element.
  struct Stretch {
    int ia = -1, ib = -1;
    double l0 = 1, xiStart = 0, xiEnd = 1;  ///< domain ξ-range
  };

  Beam2D(std::string name, const BeamSection& section);

  const BeamSection& section() const { return section_; }
  int numNodes() const { return static_cast<int>(nodes_.size()); }
  const Node& node(int n) const { return nodes_.at(n); }
  int numElements() const { return static_cast<int>(elements_.size()); }
  const Element& element(int e) const { return elements_.at(e); }
  double xiBegin() const { return nodes_.front().xi; }
  double xiEnd() const { return nodes_.back().xi; }

  /// Node at ξ (within 1e-9 of the total length), or -1.
  int nodeAt(double xi) const;
  /// Element containing ξ (the first one at a shared node); ξ must be inside the beam.
  int elementAt(double xi) const;
  CoordId coord(int n, int comp) const { return nodes_.at(n).coord + comp; }
  /// Unified index of (node, component); valid after bind().
  int index(int n, int comp) const { return nodeIdx_[3 * n + comp]; }

  /// Interpolated fields at ξ (linear in each element).
  Field field(double xi, const Eval& e) const;
  /// Material coordinate X(ξ) [m] at the current state.
  virtual double materialCoordinate(double xi, const Eval& e) const = 0;
  virtual Stretch stretch(int element) const = 0;
  /// Global position of the material at ξ with displacement (u1, u2) in the beam frame.
  virtual std::array<double, 2> position(double xi, double u1, double u2, const Eval& e) const = 0;
  /// Converts a global vector to the beam frame and back (identity for BeamGE2D).
  virtual std::array<double, 2> toBeamFrame(double fx, double fy) const { return {fx, fy}; }
  virtual std::array<double, 2> toGlobal(double u1, double u2) const { return {u1, u2}; }
  /// Reference angle of element e [rad] (0 for SlidingBeam2D, whose frame is its own).
  virtual double elementAngle(int e) const { return 0.0; }
  /// Records that `by` refers to elements or interior nodes by number, so that the
  /// element numbering must not change (a sliding beam's topology events, docs/theory.md
  /// §T-14.1; a material beam never changes it).
  virtual void pinMesh(const std::string& by) const {}
  /// ∂ξ/∂X of element e at the current state (1 for material elements).
  double jacobianOf(int e, const Eval& ev) const;
  /// Section forces (N [N], Q [N], M [N m]) of element e at its midpoint.
  std::array<double, 3> sectionForces(int e, const Eval& ev) const;

  /// Initial value (and rate) of component `comp` (0 u1, 1 u2, 2 θ) as expressions of ξ
  /// (variable `xi`), on domain `domain` or all domains (-1). Later calls override.
  void addInitialField(int domain, int comp, std::shared_ptr<Expression> value, std::shared_ptr<Expression> rate);
  void initialize(State& s) const override;
  /// Linear and angular momentum of the material, ∫ ρA ṙ dX and ∫ (r × ρA ṙ + ρI θ̇) dX,
  /// by 2-point Gauss (exact for linear elements).
  Momentum momentum(const Eval& e) const override;
  /// Gravity as a distributed load ρA g per unit reference length on every element.
  std::unique_ptr<Component> weight(const std::string& name, std::array<double, 2> g,
                                    std::shared_ptr<const TimeFunction> scale) const override;
  std::string coordinateLabel(int i) const override;
  void draw(const Eval& e, Drawing& d) const override;

 protected:
  /// Creates nodes with coordinates at the given ξ (increasing).
  void createNodes(DofMap& dofs, const std::vector<double>& xi);
  void bindNodes(const DofMap& dofs);
  /// Gathers the 6 nodal values of element e from vector v.
  void gather(int e, const double* v, double* out) const {
    const int* ia = &nodeIdx_[3 * elements_[e].a];
    const int* ib = &nodeIdx_[3 * elements_[e].b];
    for (int c = 0; c < 3; ++c) {
      out[c] = v[ia[c]];
      out[3 + c] = v[ib[c]];
    }
  }
  /// Velocity (u̇1, u̇2, θ̇) of the material at local position s ∈ [0, 1] of element e
  /// (beam frame), and dX/dξ of the element. Material elements: interpolated rates.
  virtual std::array<double, 3> materialVelocity(int e, double s, const Eval& ev) const;
  virtual double stretchFactor(int e, const Eval& ev) const { return 1.0; }
  /// Extra per-cell data for drawing (domain numbers etc.).
  virtual void drawCellData(int e, int cell, Drawing& d) const {}

  BeamSection section_;
  std::vector<Node> nodes_;
  std::vector<Element> elements_;
  std::vector<int> nodeIdx_;

 private:
  struct InitialField {
    int domain, comp;
    std::shared_ptr<Expression> value, rate;
  };
  std::vector<InitialField> initial_;
};

}  // namespace slidebeam
