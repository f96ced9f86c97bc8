#pragma once
// Command-line options that describe a pipe problem, shared by `minimize` and `bench minimize`.

#include <CLI/CLI.hpp>
#include <array>
#include <string>

#include "body/lattice.h"
#include "body/pipe_constraint.h"
#include "solve/shape_checks.h"
#include "solve/shape_solver.h"

namespace defvol::app {

struct PipeOptions {
  std::string lattice = "21x3x3";            ///< masses along x, y, z
  long long max_masses = kDefaultMaxMasses;  ///< the lattice's cap
  std::string size = "1,0.1,0.1";            ///< overall rest size [m]
  std::string spacing;                       ///< or the spring lengths [m]
  double youngs_modulus = 2e6;               ///< [Pa]
  double poisson_ratio = 0.3;
  double lambda = 0.0, mu = 0.0;  ///< Lamé constants instead of (E, ν), when both set
  bool lame_given = false;
  double zeta = 0.5;
  std::string model = "springs";
  std::string law = "neo-hookean";  ///< with model fem
  std::string solver = "newton";
  std::string psd_model = "gauss-newton";
  double tolerance = 1e-6;
  int max_iterations = 0;
  double strain_limit = 0.1;
  double curvature_limit = 10.0;

  /// Registers the options on a CLI11 subcommand.
  void add(CLI::App& cmd);

  Result<LatticeSettings> latticeSettings() const;
  /// latticeSettings(), then Lattice::create: the first error of either.
  Result<Lattice> buildLattice() const;
  Result<SolverSettings> solverSettings() const;
  Result<ShapeLimits> limits() const;
};

/// "21x3x3" → {21, 3, 3}.
Result<std::array<int, 3>> parseDims(const std::string& text, const std::string& what);
/// "a,b,c" with n finite numbers.
Result<std::vector<double>> parseNumbers(const std::string& text, size_t n,
                                         const std::string& what);
/// "x,y,z,θ,φ", angles in degrees → a constraint in radians.
Result<PipeConstraint> parseConstraintDegrees(const std::string& text);

}  // namespace defvol::app
