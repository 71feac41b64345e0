// SlidingBeam2D: a geometrically exact shear-deformable planar beam in the stretched,
// non-material coordinate ξ over n variable domains (docs/theory.md §T-2–T-4).
//
// Domain i covers ξ ∈ [ξ_i, ξ_{i+1}] with reference length l_i0 and current material
// length l_i = X_{i+1} − X_i. The boundaries X_k are coordinates of the model: fixed
// material points (the default, eliminated), kinematic X_k = p(t) (eliminated), or free
// unknowns that some constraint determines (interior boundaries only, formulation §4).
// Displacements (u1, u2) and θ are in the beam frame: origin P0 and angle β, so that the
// global position of the material at ξ is P0 + R(β) ((X + u1) e1 + u2 e2).
#pragma once
#include <optional>

#include "core/chain_layout.h"
#include "elements/beam2d.h"
#include "elements/sliding_element.h"

namespace slidebeam {

class SlidingBeam2D final : public Beam2D {
 public:
  struct DomainSpec {
    std::string name;
    double length;             ///< reference length l_i0 in ξ [m]
    int elements;              ///< element count (≥ 1; 0: an outer domain that starts empty, §T-14.4)
    std::optional<double> X0;  ///< initial X_i of the domain's start; default ξ_i
  };
  /// Thresholds of the topology events (docs/theory.md §T-14). Lengths are material [m];
  /// unset ones are fractions of the mean element length h̄ = (X_end − X_0)/N at the start.
  struct Rereferencing {
    /// Elements are redistributed between the domains when the longest element material
    /// length exceeds `ratio` times the shortest (and the redistribution changes a count).
    double ratio = 20;
    bool ratioGiven = false;            ///< set explicitly (then a pinned mesh is an error)
    std::optional<double> minLength;    ///< a mortal domain dies below it; default h̄
    std::optional<double> birthLength;  ///< an empty domain is born at it; default 2 h̄
  };
  struct Domain {
    std::string name;
    double xi0, xi1;  ///< ξ_i, ξ_{i+1}
    int firstElement, numElements;
  };
  enum class BoundaryMode { Fixed, Kinematic, Free };

  /// Builds nodes and boundaries. `endX0` is the initial X of the last boundary
  /// (default: its ξ). Throws InputError for empty domains or decreasing X0.
  SlidingBeam2D(std::string name, const BeamSection& section, const std::vector<DomainSpec>& domains,
                std::optional<double> endX0, double originX, double originY, double angle, DofMap& dofs);

  std::string typeName() const override { return "slidingBeam"; }

  int numDomains() const { return static_cast<int>(domains_.size()); }
  const Domain& domain(int i) const { return domains_.at(i); }
  /// Elements [first, last] of domains d0..d1 (d0 ≤ d1).
  std::pair<int, int> elementRange(int d0, int d1) const {
    return {domains_.at(d0).firstElement, domains_.at(d1).firstElement + domains_.at(d1).numElements - 1};
  }
  /// Domain by name, or -1.
  int domainIndex(const std::string& name) const;
  int numBoundaries() const { return numDomains() + 1; }
  double boundaryXi(int k) const { return k < numDomains() ? domains_[k].xi0 : domains_.back().xi1; }
  int boundaryNode(int k) const { return nodeAt(boundaryXi(k)); }
  CoordId boundaryCoord(int k) const { return boundary0_ + k; }
  int boundaryIndex(int k) const { return boundaryIdx_.at(k); }
  double initialX(int k) const { return X0_.at(k); }
  BoundaryMode boundaryMode(int k) const { return mode_.at(k); }
  /// Boundary k is X_k = p(t). `by` names the object asking, for messages.
  void setBoundaryKinematic(int k, TimeFunctionPtr p, const std::string& by);
  /// Boundary k becomes an unknown determined by a constraint of object `by`.
  /// Throws InputError for an outer boundary (docs/theory.md §T-4: outer boundaries must
  /// be fixed material points or kinematically prescribed) or when already claimed.
  void setBoundaryFree(int k, const std::string& by);
  /// Initial rate Ẋ_k(0) of a free boundary; without it the dynamic solver makes it
  /// consistent with the constraints.
  void setInitialBoundaryRate(int k, double rate) { Xd0_.at(k) = rate; }
  /// Current material length of domain i [m].
  double domainLength(int i, const Eval& e) const { return e.z[boundaryIdx_[i + 1]] - e.z[boundaryIdx_[i]]; }
  /// Stops with NumericalError once a domain's material length falls below this
  /// fraction of its reference length (default 1e-3).
  void setCollapseRatio(double r) { collapseRatio_ = r; }

  /// Topology events (docs/theory.md §T-14).
  void setRereferencing(const Rereferencing& r);
  const Rereferencing& rereferencing() const { return reref_; }
  /// Domain i has elements (an empty domain has none and zero ξ-length).
  bool alive(int i) const { return domains_.at(i).numElements > 0; }
  /// Marks outer domain i as one that may vanish and reappear (a guide at its inner
  /// boundary answers for it). Throws InputError for an interior domain.
  void setMortal(int i, const std::string& by);
  bool mortal(int i) const { return mortal_.at(i); }
  /// Material length below which a mortal domain dies, and at which one is born [m].
  double deathLength() const { return deathLength_; }
  double birthLength() const { return birthLength_; }
  /// Requests for the next event: mortal domain i vanishes, or empty domain i reappears
  /// with its inner boundary at material X with rate Xdot [m, m/s].
  void requestDeath(int i);
  void requestBirth(int i, double X, double Xdot);
  /// The element numbering must not change (something refers to an element or an
  /// interior node by number); `by` names it. Re-referencing is then off for this beam,
  /// and an error when its thresholds were set explicitly.
  void pinMesh(const std::string& by) const override;
  bool meshPinned() const { return !pins_.empty(); }
  /// ξ of the material point X at e (in its live domain), NaN outside the beam.
  double xiOfMaterial(double X, const Eval& e) const;
  /// The outer boundary at the far end of mortal domain i (0 or numDomains()).
  int outerBoundaryOf(int i) const { return i == 0 ? 0 : numDomains(); }
  /// Element material length ratio (longest/shortest) over the live domains at e.
  double elementLengthRatio(const Eval& e) const;
  bool planTopology(const Eval& e) override;
  void adaptTopology(const Eval& e, DofMap& dofs, std::vector<std::string>& log) override;
  void transferState(State& s) const override;

  /// Ablation of transport terms (tests only, see SlidingTerms).
  void setOmittedTerms(unsigned omit) { omit_ = omit; }
  const double* inertia() const { return irho_; }

  void prepare(DofMap& dofs) override;
  void bind(const DofMap& dofs, SparseAssembler& pattern) override;
  void initialize(State& s) const override;
  void addResidual(const Eval& e, double* r) const override;
  bool addResidualScale(const Eval& e, double* scale) const override;
  void addJacobian(const Eval& e, const JacobianCoefficients& c, SparseAssembler& J) const override;
  ElementEnergy energy(const Eval& e) const override;
  void checkState(const Eval& e) const override;
  std::string coordinateLabel(int i) const override;

  double materialCoordinate(double xi, const Eval& e) const override;
  Stretch stretch(int e) const override;
  std::array<double, 2> position(double xi, double u1, double u2, const Eval& e) const override;
  std::array<double, 2> toBeamFrame(double fx, double fy) const override;
  std::array<double, 2> toGlobal(double u1, double u2) const override;
  std::array<double, 3> materialVelocity(int e, double s, const Eval& ev) const override;
  double stretchFactor(int e, const Eval& ev) const override;
  /// Unified indices of element e: (q(6), X_{i+1}, X_i).
  const std::array<int, 8>& elementIndices(int e) const { return elemIdx_[e]; }
  /// Origin P0 [m] of the beam frame (global).
  std::array<double, 2> origin() const { return {ox_, oy_}; }
  /// Node at xi: p = P0 + R(β)((X(ξ) + u1) e1 + u2 e2), α = β + θ, with
  /// X(ξ) = X_i + w (X_{i+1} − X_i); the boundaries must be driven (a material point).
  Attachment attachmentAt(double xi) const override;
  /// Name of boundary k, "<domain>.start" or "<last domain>.end".
  std::string boundaryName(int k) const;

 private:
  // r += the element residuals, or their magnitudes (addResidualScale).
  void assembleResidual(const Eval& e, double* r, bool magnitudes) const;
  // Rebuilds domains, elements and node ξ from the boundary ξ values and the counts.
  void layOut(const std::vector<double>& boundaryXi, const std::vector<int>& counts);
  // Boundary ξ values when the domains marked live have elements: an empty domain's
  // ξ-range belongs to its neighbour (docs/theory.md §T-14.4).
  std::vector<double> boundaryXiFor(const std::vector<bool>& live) const;
  // Node ξ values of that layout.
  static std::vector<double> nodeXi(const std::vector<double>& boundaryXi, const std::vector<int>& counts);
  // Element counts proportional to the material lengths of the live domains.
  std::vector<int> balancedCounts(const std::vector<double>& lengths, const std::vector<bool>& live) const;
  void gather8(int e, const double* v, double* out) const {
    const auto& ix = elemIdx_[e];
    for (int i = 0; i < 8; ++i) out[i] = v[ix[i]];
  }
  std::vector<Domain> domains_;
  std::vector<SlidingElementConstants> consts_;
  std::vector<SlidingConstantsOf<Pack4>> consts4_;  // consts_ by groups of four (forEachElement4)
  std::vector<double> X0_;
  std::vector<std::optional<double>> Xd0_;
  std::vector<BoundaryMode> mode_;
  std::vector<TimeFunctionPtr> kinematic_;
  std::vector<std::string> claimedBy_;
  CoordId boundary0_ = -1;
  std::vector<int> boundaryIdx_;
  std::vector<std::array<int, 8>> elemIdx_;
  ChainLayout<8> chain_;  // elemIdx_ classified for the residual loop's gathers and scatters
  std::vector<BlockId> blocks_;
  double irho_[3];
  double ox_, oy_, cb_, sb_;
  double collapseRatio_ = 1e-3;
  Rereferencing reref_;
  std::vector<double> specXi_;  // the scene's ξ-length of each domain (restored at birth)
  std::vector<bool> mortal_;
  mutable std::vector<std::string> pins_;
  double deathLength_ = 0, birthLength_ = 0;
  std::vector<int> deaths_;
  struct Birth {
    int domain;
    double X, Xdot;
  };
  std::vector<Birth> births_;
  // What the last event carried over: per node (u1, u2, θ, their rates), per boundary (X, Ẋ).
  std::vector<std::array<double, 6>> nodeValues_;
  std::vector<std::array<double, 2>> boundaryValues_;
  bool rebalance_ = false, transferPending_ = false;
  mutable std::vector<double> buffer_;  // per-element results of the parallel loops
  unsigned omit_ = 0;
};

}  // namespace slidebeam
