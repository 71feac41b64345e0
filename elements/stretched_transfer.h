// Transfer of the nodal fields of a sliding beam from one stretched mesh to another at
// the same physical state (docs/theory.md §T-14.2, (T-60)–(T-61)).
//
// A node of either mesh is described by its material coordinate X and the rate Ẋ that
// the stretched map gives it (Ẋ = (1 − w) Ẋ_i + w Ẋ_{i+1} in its domain). Values are
// interpolated linearly in X within the old element that holds the new node's X (the
// element's own interpolation; error O(h²) in the field's second derivative); rates
// carry the material velocity V = Ũ_t − U_X Ẋ over unchanged:
//   Ũ'_t = Ũ_t + U_X (Ẋ' − Ẋ),
// with U_X the slope of the old element. At a node whose X and Ẋ are unchanged (a domain
// boundary) both are copied exactly.
#pragma once
#include <array>
#include <vector>

namespace slidebeam {

struct StretchedNodes {
  std::vector<double> X, Xdot;                 ///< material coordinate [m] and its rate [m/s]
  std::vector<std::array<double, 3>> u, udot;  ///< (u1, u2, θ) and their rates at fixed ξ
};

/// Fills `to.u`, `to.udot` from `from` at the nodes `to.X`, `to.Xdot`. `from.X` must
/// increase; a new X outside [from.X.front(), from.X.back()] (round-off) is clamped.
/// Within each segment [first, last] of new nodes (a domain) the positions are rebuilt
/// from the old strains instead (strainConserving, (T-61)).
void transferStretched(const StretchedNodes& from, StretchedNodes& to,
                       const std::vector<std::array<int, 2>>& segments = {});

/// Rebuilds the positions (u1, u2) of the interior nodes of segment [first, last] of
/// `to` so that every new element carries the old axial and shear strains averaged over
/// its material span, ε̄ and γ̄ (docs/theory.md (T-61)): chords ΔX R(θ̄)(1 + ε̄, γ̄) from
/// the segment's first node, closed on its last node by a uniform axial strain and a
/// rotation bump c·6s(1 − s) that vanishes at both ends. Interpolating u1, u2 and θ
/// separately would leave O(h²) strains that the stiff axial and shear rigidities turn
/// into large spurious energies; bending (EI κ², κ = θ') keeps the interpolated θ.
void conserveStrains(const StretchedNodes& from, StretchedNodes& to, int first, int last);

}  // namespace slidebeam
