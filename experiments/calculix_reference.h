#pragma once
// The fidelity benchmark's reference (docs/model.md "Against CalculiX"): a solid bar of the
// lattice's hull in CalculiX, face A clamped and face B moved rigidly to a pipe constraint, solved
// with NLGEOM on C3D8I hexahedra (incompatible modes), and its internal energy read back. The deck
// is written from the same constraint the lattice is given, so anyone with `ccx` can audit the
// stated figures.

#include <array>
#include <string>

#include "body/material.h"
#include "body/pipe_constraint.h"
#include "core/result.h"

namespace defvol {

struct CalculixBar {
  std::array<double, 3> size{0.8, 0.03, 0.03};  ///< length (x), width (y), height (z) [m]
  std::array<int, 3> elements{80, 4, 4};        ///< C3D8I elements along x, y, z
  double young = 1e6;                           ///< [Pa]
  double poisson = 0.3;
  /// Increments of the displacement ramp: each at most 1/increments of it, cut back by
  /// CalculiX's automatic incrementation where Newton would diverge (the 90° bend needs it).
  int increments = 40;
};

/// The input deck: nodes, C3D8I elements, *ELASTIC (St. Venant–Kirchhoff under NLGEOM), face A
/// (x = 0) clamped, face B (x = length) displaced to c + R_B (p − (length, 0, 0)), the total
/// internal energy printed (*EL PRINT, ELSE, TOTALS=ONLY).
std::string calculixDeck(const CalculixBar& bar, const PipeConstraint& constraint,
                         const std::string& title);

/// The total internal energy [J] at the end of the step, from the .dat file's text.
Result<double> calculixEnergy(const std::string& dat_text);

/// Writes the deck as DIR/NAME.inp, runs `ccx NAME` in DIR (its output in DIR/NAME.log) and
/// reads DIR/NAME.dat. An Error says what failed: the program, its exit status, or the file.
Result<double> runCalculix(const std::string& ccx, const std::string& dir, const std::string& name,
                           const CalculixBar& bar, const PipeConstraint& constraint);

}  // namespace defvol
