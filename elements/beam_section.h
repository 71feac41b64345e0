// Cross-section properties of a planar shear-deformable beam (docs/theory.md §T-1).
#pragma once
#include <string>

namespace slidebeam {

/// Stiffness and inertia per unit reference length.
struct BeamSection {
  double EA = 0;    ///< axial stiffness [N]
  double GA = 0;    ///< shear stiffness kGA [N]
  double EI = 0;    ///< bending stiffness [N m²]
  double rhoA = 0;  ///< mass per length [kg/m]
  double rhoI = 0;  ///< rotary inertia per length [kg m]

  /// From material and rectangular section b×h: A = b h, I = b h³/12, G = E/(2(1+ν)),
  /// kGA = k G A. Units: E [N/m²], rho [kg/m³], b, h [m].
  static BeamSection fromMaterial(double E, double nu, double k, double rho, double b, double h);
  /// Empty if valid; otherwise what is wrong ("EA must be positive").
  std::string problem() const;
};

}  // namespace slidebeam
