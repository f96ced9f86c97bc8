// The finite-element model (docs/model.md "Finite elements"): the partition into blocks, the
// element's derivatives against finite differences, the patch test, invariance under rigid
// motions, the neo-Hookean barrier, CalculiX's energies on the fidelity cases, and no inverted
// cell under the compressed constraints.

#include <gtest/gtest.h>

#include <Eigen/Dense>
#include <Eigen/Geometry>
#include <cmath>
#include <numeric>
#include <random>

#include "body/elastic_model.h"
#include "body/energy.h"
#include "body/fem_energy.h"
#include "body/fem_mesh.h"
#include "body/hyperelastic_law.h"
#include "body/initial_guess.h"
#include "body/lattice.h"
#include "body/pipe_constraint.h"
#include "core/units.h"
#include "solve/equilibrium_check.h"
#include "solve/reduced_hessian.h"
#include "solve/shape_checks.h"
#include "solve/shape_solver.h"

namespace defvol {
namespace {

Lattice femLattice(std::array<int, 3> dims, std::array<double, 3> size, FemLaw law,
                   double young = 1e6, double poisson = 0.3) {
  LatticeSettings s;
  s.dims = dims;
  s.spacing = LatticeSettings::spacingForSize(dims, size);
  s.material = materialFromYoungPoisson(young, poisson).value();
  s.energy_model = EnergyModel::kFem;
  s.fem.law = law;
  Result<Lattice> l = Lattice::create(s);
  EXPECT_TRUE(l.ok());
  return std::move(l).value();
}

// Uniform in [lo, hi) from the engine's raw output (the same on every standard library).
double uniform(std::mt19937& rng, double lo, double hi) {
  return lo + (hi - lo) * (static_cast<double>(rng()) / 4294967296.0);
}

// A smooth bend-and-twist of the rest shape plus a small random jitter: a shape with every strain
// component, inside the neo-Hookean domain.
Positions deformed(const Lattice& lattice, unsigned seed) {
  std::mt19937 rng(seed);
  Positions X = lattice.rest();
  const double L = lattice.length();
  const double h = std::min({lattice.spacing()[0], lattice.spacing()[1], lattice.spacing()[2]});
  for (int m = 0; m < X.rows(); ++m) {
    const Eigen::Vector3d p = X.row(m);
    const double s = p.x() / L;
    const Eigen::Matrix3d R = Eigen::AngleAxisd(0.4 * s, Eigen::Vector3d::UnitZ()).matrix() *
                              Eigen::AngleAxisd(0.3 * s, Eigen::Vector3d::UnitX()).matrix();
    Eigen::Vector3d q = R * Eigen::Vector3d(1.03 * p.x(), 0.97 * p.y(), p.z());
    for (int a = 0; a < 3; ++a)
      q(a) += uniform(rng, -0.05 * h, 0.05 * h);
    X.row(m) = q;
  }
  return X;
}

TEST(FemMesh, BlocksCoverEveryCellOnceAndAreSymmetric) {
  for (int n = 2; n <= 40; ++n) {
    const auto blocks = femBlocks(n, FemElementKind::kQuadratic);
    int next = 0;
    for (const auto& b : blocks) {
      EXPECT_EQ(b[0], next);
      EXPECT_GE(b[1], 1);
      EXPECT_LE(b[1], 3);
      next += b[1];
    }
    EXPECT_EQ(next, n - 1);
    for (size_t i = 0; n != 6 && i < blocks.size(); ++i)  // end for end, but 5 = 2 + 3
      EXPECT_EQ(blocks[i][1], blocks[blocks.size() - 1 - i][1]) << n;
    if (n > 2) {
      for (const auto& b : blocks)
        EXPECT_GE(b[1], 2) << "a single cell only when there is one, n = " << n;
    }
  }
}

TEST(FemMesh, EveryMassIsANodeAndTheWeightsSumToTheHull) {
  const Lattice lattice = femLattice({6, 4, 2}, {0.5, 0.09, 0.02}, FemLaw::kNeoHookean);
  const FemMesh mesh = FemMesh::build(lattice.settings().dims, lattice.settings().spacing);
  std::vector<int> seen(lattice.massCount(), 0);
  double volume = 0.0;
  for (int e = 0; e < mesh.elementCount(); ++e) {
    const FemElementType& t = mesh.typeOf(e);
    for (int a = 0; a < t.node_count; ++a)
      ++seen[mesh.nodesOf(e)[a]];
    volume += std::accumulate(t.weight.begin(), t.weight.end(), 0.0);
  }
  for (int m = 0; m < lattice.massCount(); ++m)
    EXPECT_GE(seen[m], 1) << "mass " << m;
  EXPECT_NEAR(volume, 0.5 * 0.09 * 0.02, 1e-15);
  // 5 cells along x: a pair and a triple; 3 across y: one cubic block; 1 along z: linear.
  EXPECT_EQ(mesh.elementCount(), 2);
  EXPECT_EQ(mesh.types.size(), 2u);
}

// The reduced integration along the pipe must not leave a deformation that costs nothing: the
// free lattice's rest Hessian has exactly the six rigid motions as its null space, on lattices
// of every block shape (single elements, cubic blocks, a linear cross-section).
TEST(FemMesh, NoZeroEnergyModeButTheRigidMotions) {
  for (const std::array<int, 3> dims : {std::array<int, 3>{3, 3, 3},
                                        {4, 3, 3},
                                        {6, 3, 3},
                                        {8, 2, 2},
                                        {10, 3, 2},
                                        {7, 5, 3},
                                        {32, 3, 3}}) {
    const Lattice lattice =
        femLattice(dims, {0.04 * (dims[0] - 1), 0.03, 0.04}, FemLaw::kStVenantKirchhoff);
    const Eigen::MatrixXd H(hessian(lattice, lattice.rest()));
    const Eigen::VectorXd ev = Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd>(H).eigenvalues();
    const double scale = ev(ev.size() - 1);
    int zero = 0;
    for (int i = 0; i < ev.size(); ++i)
      zero += std::abs(ev(i)) <= 1e-9 * scale;
    EXPECT_EQ(zero, 6) << dims[0] << "x" << dims[1] << "x" << dims[2];
    EXPECT_GT(ev(6), 1e-7 * scale) << dims[0] << "x" << dims[1] << "x" << dims[2];
  }
}

// The laws' stresses are the derivatives of their densities (central differences); their second
// derivatives are checked through the element (GradientAndHessianMatchFiniteDifferences).
TEST(HyperelasticLaw, StressIsTheDerivativeOfTheDensity) {
  const Material m = materialFromYoungPoisson(1e6, 0.3).value();
  Eigen::Matrix3d F;
  F << 1.1, 0.2, -0.1, 0.05, 0.9, 0.15, -0.2, 0.1, 1.05;
  for (FemLaw law : {FemLaw::kNeoHookean, FemLaw::kStVenantKirchhoff}) {
    Eigen::Matrix3d P;
    energyDensity(law, m, F, &P);
    const double h = 1e-6;
    for (int p = 0; p < 9; ++p) {
      Eigen::Matrix3d Fp = F, Fm = F;
      Fp(p / 3, p % 3) += h;
      Fm(p / 3, p % 3) -= h;
      const double dpsi = (energyDensity(law, m, Fp) - energyDensity(law, m, Fm)) / (2 * h);
      EXPECT_NEAR(dpsi, P(p / 3, p % 3), 1e-6 * P.cwiseAbs().maxCoeff()) << toString(law);
    }
  }
}

TEST(FemEnergy, RestIsFreeOfEnergyAndForce) {
  for (FemLaw law : {FemLaw::kNeoHookean, FemLaw::kStVenantKirchhoff}) {
    const Lattice lattice = femLattice({7, 3, 4}, {0.6, 0.05, 0.08}, law);
    Positions G;
    // Round-off only: the density's terms are O(μ) each and cancel at rest.
    const double volume = 0.6 * 0.05 * 0.08, mu = lattice.settings().material.mu;
    EXPECT_NEAR(energyAndGradient(lattice, lattice.rest(), G), 0.0, 1e-13 * mu * volume);
    EXPECT_LE(G.cwiseAbs().maxCoeff(), 1e-9 * lattice.forceScale());
  }
}

// Central differences of the energy and of the gradient: the error of the analytic ones must be
// far below the differences' own truncation error, which at step h·1e-6 is about 1e-9 relative.
TEST(FemEnergy, GradientAndHessianMatchFiniteDifferences) {
  for (FemLaw law : {FemLaw::kNeoHookean, FemLaw::kStVenantKirchhoff}) {
    // 6×4×2: quadratic, cubic and linear blocks all present.
    const Lattice lattice = femLattice({6, 4, 2}, {0.5, 0.09, 0.02}, law);
    const Positions X = deformed(lattice, 7);
    Positions G;
    const double e = energyAndGradient(lattice, X, G);
    ASSERT_TRUE(std::isfinite(e));
    const double step = 1e-6 * 0.02;
    const Eigen::SparseMatrix<double> H = hessian(lattice, X);
    const Eigen::MatrixXd Hd(H);
    double g_err = 0.0, h_err = 0.0;
    for (int m = 0; m < lattice.massCount(); ++m)
      for (int a = 0; a < 3; ++a) {
        Positions Xp = X, Xm = X;
        Xp(m, a) += step;
        Xm(m, a) -= step;
        const double fd = (energy(lattice, Xp) - energy(lattice, Xm)) / (2.0 * step);
        g_err = std::max(g_err, std::abs(fd - G(m, a)));
        Positions Gp, Gm;
        energyAndGradient(lattice, Xp, Gp);
        energyAndGradient(lattice, Xm, Gm);
        const Eigen::VectorXd col = (flat(Gp) - flat(Gm)) / (2.0 * step);
        h_err = std::max(h_err, (col - Hd.col(3 * m + a)).cwiseAbs().maxCoeff());
      }
    EXPECT_LE(g_err, 1e-6 * G.cwiseAbs().maxCoeff()) << toString(law);
    EXPECT_LE(h_err, 1e-6 * Hd.cwiseAbs().maxCoeff()) << toString(law);
    EXPECT_LE((Hd - Hd.transpose()).cwiseAbs().maxCoeff(), 1e-9 * Hd.cwiseAbs().maxCoeff());
  }
}

// Squashed along the pipe to 70 % (the exact Hessian indefinite) or stretched to 180 % (where
// the neo-Hookean c = μ − λ ln J turns negative), twisted and jittered: the semidefinite model
// has no negative eigenvalue.
TEST(FemEnergy, SemidefiniteModelHasNoNegativeEigenvalue) {
  for (FemLaw law : {FemLaw::kNeoHookean, FemLaw::kStVenantKirchhoff})
    for (double stretch : {0.7, 1.8}) {
      const Lattice lattice = femLattice({5, 3, 3}, {0.3, 0.06, 0.06}, law);
      Positions X = deformed(lattice, 11);
      X.col(0) *= stretch;
      const Eigen::MatrixXd exact(hessian(lattice, X));
      const Eigen::MatrixXd model(hessian(lattice, X, HessianModel::kGaussNewton));
      const double scale = exact.cwiseAbs().maxCoeff();
      if (stretch < 1.0) {  // (stretched, the exact Hessian is semidefinite too)
        EXPECT_LT(Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd>(exact).eigenvalues().minCoeff(),
                  -1e-6 * scale)
            << toString(law) << " " << stretch;
      }
      EXPECT_GE(Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd>(model).eigenvalues().minCoeff(),
                -1e-10 * scale)
          << toString(law) << " " << stretch;
    }
}

// The patch test: with every boundary mass on an affine map x = F X + c, the minimum puts every
// interior mass on it too, and the energy is the hull's volume times Ψ(F).
TEST(FemEnergy, PatchTestReproducesAUniformStrainExactly) {
  for (FemLaw law : {FemLaw::kNeoHookean, FemLaw::kStVenantKirchhoff}) {
    const Lattice lattice = femLattice({7, 5, 5}, {0.3, 0.1, 0.1}, law);
    Eigen::Matrix3d F;
    F << 1.08, 0.05, -0.02, 0.03, 0.95, 0.04, -0.01, 0.02, 1.02;
    const Eigen::Vector3d c(0.01, -0.02, 0.03);
    FixedMasses fixed;
    std::vector<Eigen::Vector3d> targets;
    Positions affine = lattice.rest();
    for (int m = 0; m < lattice.massCount(); ++m) {
      affine.row(m) = (F * lattice.rest().row(m).transpose() + c).transpose();
      const auto ijk = lattice.coords(m);
      const bool boundary = ijk[0] == 0 || ijk[0] == lattice.nx() - 1 || ijk[1] == 0 ||
                            ijk[1] == lattice.ny() - 1 || ijk[2] == 0 || ijk[2] == lattice.nz() - 1;
      if (boundary) {
        fixed.indices.push_back(m);
        targets.push_back(affine.row(m).transpose());
      }
    }
    fixed.targets.resize(static_cast<Eigen::Index>(targets.size()), 3);
    for (size_t r = 0; r < targets.size(); ++r)
      fixed.targets.row(static_cast<Eigen::Index>(r)) = targets[r].transpose();
    Positions start = affine;
    start.array() += 0.002;  // interior masses off the map; the solver puts the fixed ones back
    SolverSettings tight;
    tight.tolerance = 1e-11;  // positions to 1e-9 m need forces far below the default tolerance
    const SolveResult r = minimize(lattice, fixed, start, tight);
    ASSERT_TRUE(r.converged()) << toString(r.status);
    EXPECT_LE((r.positions - affine).cwiseAbs().maxCoeff(), 1e-9);
    const double volume = 0.3 * 0.1 * 0.1;
    EXPECT_NEAR(r.energy, volume * energyDensity(law, lattice.settings().material, F),
                1e-9 * r.energy);
  }
}

TEST(FemEnergy, RigidMotionsChangeNothing) {
  const Lattice lattice = femLattice({9, 3, 3}, {0.4, 0.04, 0.04}, FemLaw::kStVenantKirchhoff);
  const Positions X = deformed(lattice, 3);
  const Eigen::Matrix3d R =
      Eigen::AngleAxisd(1.1, Eigen::Vector3d(0.3, -0.5, 0.8).normalized()).matrix();
  const Eigen::Vector3d t(2.0, -1.0, 0.5);
  Positions Y = X;
  for (int m = 0; m < X.rows(); ++m)
    Y.row(m) = (R * X.row(m).transpose() + t).transpose();
  Positions GX, GY;
  const double ex = energyAndGradient(lattice, X, GX), ey = energyAndGradient(lattice, Y, GY);
  EXPECT_NEAR(ey, ex, 1e-10 * ex);
  const Positions rotated = (R * GX.transpose()).transpose();
  EXPECT_LE((GY - rotated).cwiseAbs().maxCoeff(), 1e-9 * GX.cwiseAbs().maxCoeff());
  EXPECT_NEAR(lattice.elastic().massStrain(Y).cwiseAbs().maxCoeff(),
              lattice.elastic().massStrain(X).cwiseAbs().maxCoeff(), 1e-12);
}

TEST(FemEnergy, NeoHookeanIsInfiniteWhereAnElementInverts) {
  const Lattice lattice = femLattice({5, 3, 3}, {0.2, 0.04, 0.04}, FemLaw::kNeoHookean);
  Positions X = lattice.rest();
  X.col(1) *= -1.0;  // mirrored: J < 0 everywhere
  EXPECT_EQ(energy(lattice, X), std::numeric_limits<double>::infinity());
  const Lattice stvk = femLattice({5, 3, 3}, {0.2, 0.04, 0.04}, FemLaw::kStVenantKirchhoff);
  EXPECT_NEAR(energy(stvk, X), 0.0, 1e-18);  // Ψ(FᵀF) cannot tell a mirror image
}

TEST(FemEnergy, StrainIsTheGreenLagrangePrincipalStrain) {
  const Lattice lattice = femLattice({5, 3, 3}, {0.2, 0.04, 0.04}, FemLaw::kNeoHookean);
  Positions X = lattice.rest();
  X.col(0) *= 1.1;  // E_xx = ½(1.1² − 1) = 0.105
  const Eigen::VectorXd s = massStrain(lattice, X);
  EXPECT_NEAR(s.minCoeff(), 0.105, 1e-12);
  EXPECT_NEAR(s.maxCoeff(), 0.105, 1e-12);
  EXPECT_NEAR(maxStrain(lattice, X), 0.105, 1e-12);
  X.col(0) /= 1.1 * 1.1;  // 1/1.1: E_xx = ½(1/1.21 − 1) < 0
  EXPECT_NEAR(massStrain(lattice, X).maxCoeff(), 0.5 * (1.0 / 1.21 - 1.0), 1e-12);
}

// The fidelity cases (bench fidelity): the bar of the lattice's hull, 0.8 × 0.03 × 0.03 m, E = 1
// MPa, ν = 0.3, on the 21×3×3 lattice, against CalculiX's C3D8I 80×4×4 energies. 3 % is the
// issue's bound; the element is within 0.2 % on every case (1.6 % with full integration).
TEST(FemEnergy, MatchesCalculixWithinThreePercent) {
  const Lattice lattice = femLattice({21, 3, 3}, {0.8, 0.03, 0.03}, FemLaw::kStVenantKirchhoff);
  const double L = 0.8, pi = kPi;
  const struct {
    PipeConstraint c;
    double calculix;
  } cases[] = {
      {{1.02 * L, 0, 0, 0, 0}, 0.14735},
      {{L, 0.05, 0, 0, 0}, 0.0039007},
      {{L * std::sin(pi / 6) / (pi / 6), L * (1 - std::cos(pi / 6)) / (pi / 6), 0, pi / 6, 0},
       0.011596},
      {{L / (pi / 2), L / (pi / 2), 0, pi / 2, 0}, 0.10429},
  };
  for (const auto& k : cases) {
    const SolveResult r = minimize(lattice, k.c.fixedMasses(lattice), hermiteGuess(lattice, k.c));
    ASSERT_TRUE(r.converged());
    EXPECT_NEAR(r.energy / k.calculix, 1.0, 0.03) << k.c.x << " " << k.c.y;
  }
}

// The default 1 m pipe (size 1 × 0.1 × 0.1, E = 2 MPa) compressed: the springs leave 4–7 cells
// inverted here; the neo-Hookean minimum has none and is a stable equilibrium.
TEST(FemEnergy, NeoHookeanLeavesNoInvertedCellUnderCompression) {
  const Lattice lattice = femLattice({21, 3, 3}, {1.0, 0.1, 0.1}, FemLaw::kNeoHookean, 2e6);
  const double deg = kDegree;
  for (const PipeConstraint& c :
       {PipeConstraint{0.7, 0.2, 0.05, 40 * deg, 10 * deg}, PipeConstraint{0.78, 0, 0, 0, 0},
        PipeConstraint{0.5, 0.45, 0, 90 * deg, 0}}) {
    const FixedMasses fixed = c.fixedMasses(lattice);
    const SolveResult r = minimize(lattice, fixed, hermiteGuess(lattice, c));
    ASSERT_TRUE(r.converged()) << c.x << ": " << toString(r.status);
    EXPECT_TRUE(invertedCells(lattice, r.positions).empty()) << c.x;
    const EquilibriumReport check = checkEquilibrium(lattice, fixed, r.positions, {}, false);
    EXPECT_TRUE(check.stable) << c.x;
    EXPECT_EQ(check.shape.inverted_cells, 0) << c.x;
  }
}

}  // namespace
}  // namespace defvol
