#pragma once
// Starting shapes for the minimizers.

#include "body/fixed_masses.h"
#include "body/lattice.h"
#include "body/pipe_constraint.h"

namespace defvol {

/// The paper's §4.1 guess for a pipe constraint. The centre line is the cubic Hermite curve from
/// face A's centre (the origin) to face B's, with end tangents e_x and B's axis, both scaled by s:
/// the smallest s ≥ |B − A| that makes the curve as long as the pipe at rest without looping back
/// (see tangentScale in the .cpp). A constraint closer than the rest length thus starts bent, not
/// compressed along the chord; a straight constraint keeps s = |B − A| (evenly spaced
/// cross-sections), and the rest constraint gives the rest shape. Cross-section i sits at the
/// fraction i/(nx−1) of the curve's arc length (the paper divides the parameter evenly; with long
/// tangents that bunches the middle), rotated from face A by the minimal rotation taking e_x onto
/// the curve's tangent there (no twist; a tangent opposite to e_x turns by π about z), then rolled
/// about its axis by t·ψ, where ψ is the roll that separates the minimal rotation onto B's axis
/// from B's orientation R_B (zero for bends in a plane through the x axis). Faces A and B are then
/// set to the constraint's targets. For the finite elements, a guess outside the energy's domain
/// (a curl tighter than the section) is replaced by the one of the longest shorter tangents that
/// is inside it.
///   returns #N by 3 positions
Positions hermiteGuess(const Lattice& lattice, const PipeConstraint& constraint);

/// The rest shape displaced by the harmonic extension of the fixed masses' displacements (on the
/// straight-spring graph), fixed masses at their targets: the start for constraint kinds that
/// have no better guess (a poked plate).
Positions restGuess(const Lattice& lattice, const FixedMasses& fixed);

}  // namespace defvol
