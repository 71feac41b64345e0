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
void transferStretched(const StretchedNodes& from, StretchedNodes& to);

}  // namespace slidebeam
