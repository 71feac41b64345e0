#include "elements/beam_section.h"

#include <cmath>

namespace slidebeam {

BeamSection BeamSection::fromMaterial(double E, double nu, double k, double rho, double b, double h) {
  const double A = b * h, I = b * h * h * h / 12.0, G = E / (2.0 * (1.0 + nu));
  return {E * A, k * G * A, E * I, rho * A, rho * I};
}

std::string BeamSection::problem() const {
  auto bad = [](double v) { return !std::isfinite(v) || v <= 0; };
  if (bad(EA)) return "EA must be positive and finite";
  if (bad(GA)) return "GA (k·G·A) must be positive and finite";
  if (bad(EI)) return "EI must be positive and finite";
  if (bad(rhoA)) return "rhoA must be positive and finite";
  if (!std::isfinite(rhoI) || rhoI < 0) return "rhoI must be non-negative and finite";
  return "";
}

}  // namespace slidebeam
