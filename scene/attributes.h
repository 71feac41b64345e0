// Attribute parsing shared by the beam-related scene tags.
#pragma once
#include "elements/beam_section.h"
#include "elements/sliding_beam2d.h"
#include "scene/tag.h"

namespace slidebeam {

/// Section from EA, GA, EI, rhoA, rhoI or from E, nu, shearFactor, rho, b, h.
BeamSection readSection(const Tag& t);
/// Boundary number from "<domain>.start" / "<domain>.end".
int parseBoundary(const Tag& t, const std::string& attr, const SlidingBeam2D& beam);
/// Domain number from its name.
int parseDomain(const Tag& t, const std::string& attr, const SlidingBeam2D& beam);
/// ξ from attribute `xi`, or from `at` (a boundary name) on sliding beams; checked
/// against the beam's range. With `nodeRequired`, ξ must be a node.
/// `suffix` selects attributes xi<suffix>/at<suffix> (joints: "1", "2").
double readXi(const Tag& t, const Beam2D& beam, bool nodeRequired, const std::string& suffix = "");

}  // namespace slidebeam
