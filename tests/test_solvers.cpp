// The minimizers against analytic answers (uniform stretch), the paper's Fig. 4 buckling, and each
// other; plus warm starts, determinism and bad starts.

#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "body/energy.h"
#include "body/initial_guess.h"
#include "body/pipe_constraint.h"
#include "body/spring_terms.h"
#include "solve/equilibrium_check.h"
#include "solve/shape_solver.h"

namespace defvol {
namespace {

constexpr double kDeg = M_PI / 180.0;

Lattice defaultPipe(int nx = 21) {
  LatticeSettings s;
  s.dims = {nx, 3, 3};
  s.spacing = LatticeSettings::spacingForSize(s.dims, {1.0 * (nx - 1) / 20.0, 0.1, 0.1});
  s.material = materialFromYoungPoisson(2e6, 0.3).value();
  return Lattice::create(s).value();
}

SolverSettings solver(SolverKind kind, double tolerance = 1e-8) {
  SolverSettings s;
  s.kind = kind;
  s.tolerance = tolerance;
  return s;
}

class BothSolvers : public ::testing::TestWithParam<SolverKind> {};

// Faces held apart by 2 % more than the rest length: every chain of x-springs carries the same
// tension, so each spring is exactly 1.02 lx long and nothing else deforms. The energy is then
// (nx−1)·ny·nz springs × k (0.02 lx)², with k = (ly lz / lx)(μ + λ/2).
TEST_P(BothSolvers, UniformStretchMatchesAnalyticEnergy) {
  const Lattice lattice = defaultPipe();
  const PipeConstraint c{1.02 * lattice.length(), 0, 0, 0, 0};
  const SolveResult r =
      minimize(lattice, c.fixedMasses(lattice), lattice.rest(), solver(GetParam()));
  ASSERT_TRUE(r.converged()) << toString(r.status);
  const auto& l = lattice.spacing();
  const auto& m = lattice.settings().material;
  const double k = (l[1] * l[2] / l[0]) * (m.mu + 0.5 * m.lambda);
  const double expected = 20 * 3 * 3 * k * std::pow(0.02 * l[0], 2);
  EXPECT_NEAR(r.energy, expected, 1e-9 * expected);
  for (const auto& s : lattice.straightSprings()) {
    const double len = (r.positions.row(s.q) - r.positions.row(s.p)).norm();
    EXPECT_NEAR(len, s.axis == 0 ? 1.02 * l[0] : l[s.axis], 1e-9 * l[0]);
  }
}

TEST_P(BothSolvers, RestConstraintIsAlreadyConverged) {
  const Lattice lattice = defaultPipe();
  const PipeConstraint c = PipeConstraint::rest(lattice);
  const SolveResult r =
      minimize(lattice, c.fixedMasses(lattice), hermiteGuess(lattice, c), solver(GetParam()));
  EXPECT_TRUE(r.converged());
  EXPECT_EQ(r.iterations, 0);
  EXPECT_NEAR(r.energy, 0.0, 1e-20);
}

TEST_P(BothSolvers, StopsOnTheDocumentedForceRule) {
  const Lattice lattice = defaultPipe();
  const PipeConstraint c{0.8, 0.4, 0.1, 60 * kDeg, 10 * kDeg};
  const SolverSettings s = solver(GetParam(), 1e-6);
  const SolveResult r = minimize(lattice, c.fixedMasses(lattice), hermiteGuess(lattice, c), s);
  ASSERT_TRUE(r.converged()) << toString(r.status);
  EXPECT_LE(r.grad_norm, s.tolerance * lattice.forceScale());
  EXPECT_GT(r.iterations, 0);
  // grad_norm is the largest force on a free mass at the returned shape, recomputed here.
  Positions G;
  EXPECT_DOUBLE_EQ(energyAndGradient(lattice, r.positions, G), r.energy);
  double force = 0.0;
  const auto fixed = c.fixedMasses(lattice).mask(lattice.massCount());
  for (int i = 0; i < lattice.massCount(); ++i)
    if (!fixed[i])
      force = std::max(force, G.row(i).cwiseAbs().maxCoeff());
  EXPECT_DOUBLE_EQ(force, r.grad_norm);
}

// Fig. 4: held at 75 % of its length from the straight, evenly compressed guess, the pipe sits on
// a saddle (zero force by symmetry, negative curvature: Euler buckling). The solver must leave
// it and end buckled, stable, and lower in energy.
TEST_P(BothSolvers, CompressedPipeBucklesToAStableMinimum) {
  const Lattice lattice = defaultPipe();
  const PipeConstraint c{0.75 * lattice.length(), 0, 0, 0, 0};
  const FixedMasses fixed = c.fixedMasses(lattice);
  const Positions straight = hermiteGuess(lattice, c);
  for (int m = 0; m < lattice.massCount(); ++m) {  // the guess is straight and evenly compressed
    EXPECT_NEAR(straight(m, 0), 0.75 * lattice.rest()(m, 0), 1e-12);
    EXPECT_NEAR(straight(m, 1), lattice.rest()(m, 1), 1e-12);
    EXPECT_NEAR(straight(m, 2), lattice.rest()(m, 2), 1e-12);
  }
  const double straight_energy = energy(lattice, straight);
  const ShapeLimits loose{1.0, 1e3};
  ASSERT_FALSE(checkEquilibrium(lattice, fixed, straight, loose, false).stable);

  const SolveResult r = minimize(lattice, fixed, straight, solver(GetParam(), 1e-7));
  ASSERT_TRUE(r.converged()) << toString(r.status);
  EXPECT_GE(r.saddle_escapes, 1);
  EXPECT_LT(r.energy, 0.5 * straight_energy);
  const EquilibriumReport check = checkEquilibrium(lattice, fixed, r.positions, loose, true);
  EXPECT_TRUE(check.stable);
  EXPECT_GT(check.min_eigenvalue, 0.0);
  // Buckled: the centre line has left the axis by more than the pipe's thickness (0.1 m) somewhere.
  // Newton follows the global buckling mode; CG, the reference baseline, is only required to
  // leave the saddle for a stable minimum (it tends to end in a fold near the clamped faces).
  if (GetParam() != SolverKind::kNewton)
    return;
  double deviation = 0.0;
  for (int i = 0; i < lattice.nx(); ++i) {
    const int m = lattice.index(i, 1, 1);
    deviation = std::max(deviation, std::hypot(r.positions(m, 1), r.positions(m, 2)));
  }
  EXPECT_GT(deviation, 0.1);
  // ... and the minimization restored it close to its rest length (Fig. 4b): the centre line is
  // within a few percent of it.
  double centre_line = 0.0;
  for (int i = 0; i + 1 < lattice.nx(); ++i)
    centre_line +=
        (r.positions.row(lattice.index(i + 1, 1, 1)) - r.positions.row(lattice.index(i, 1, 1)))
            .norm();
  EXPECT_NEAR(centre_line / lattice.length(), 1.0, 0.05);
}

INSTANTIATE_TEST_SUITE_P(Solvers, BothSolvers,
                         ::testing::Values(SolverKind::kNewton, SolverKind::kConjugateGradient),
                         [](const ::testing::TestParamInfo<SolverKind>& param_info) {
                           return std::string(toString(param_info.param));
                         });

// Both reach the same minimum from the same guess on a spread of bends, to 1e-6 relative energy
// (a 1e-8 force tolerance puts each within ~1e-12 of it: the energy error is quadratic in the
// force), and Newton's answer is a stable equilibrium.
TEST(Solvers, NewtonAndConjugateGradientAgree) {
  const Lattice lattice = defaultPipe();
  const PipeConstraint cases[] = {
      {0.9, 0.3, 0.0, 40 * kDeg, 0},         {0.8, 0.0, 0.4, 0, 50 * kDeg},
      {0.7, 0.5, 0.2, 80 * kDeg, 20 * kDeg}, {0.95, -0.1, -0.1, -15 * kDeg, -10 * kDeg},
      {0.6, 0.6, 0.1, 90 * kDeg, 10 * kDeg},
  };
  for (const PipeConstraint& c : cases) {
    const FixedMasses fixed = c.fixedMasses(lattice);
    const Positions guess = hermiteGuess(lattice, c);
    // 3e-8, not 1e-8: on two of these bends CG's line search meets the round-off floor of the
    // energy (≈ 1e-14 relative) at 1.9× the 1e-8 force (measured), with the energy already
    // equal to Newton's to 10 digits.
    const SolveResult n = minimize(lattice, fixed, guess, solver(SolverKind::kNewton, 3e-8));
    const SolveResult g =
        minimize(lattice, fixed, guess, solver(SolverKind::kConjugateGradient, 3e-8));
    ASSERT_TRUE(n.converged() && g.converged()) << toString(n.status) << " " << toString(g.status);
    EXPECT_NEAR(n.energy, g.energy, 1e-6 * n.energy) << "constraint x=" << c.x << " y=" << c.y;
    EXPECT_LT(n.iterations, g.iterations);
    EXPECT_TRUE(checkEquilibrium(lattice, fixed, n.positions, {1.0, 1e3}, false).stable);
  }
}

// Newton's two semidefinite fallback models lead to the same minimum.
TEST(Solvers, NewtonFallbackModelsAgree) {
  const Lattice lattice = defaultPipe();
  const PipeConstraint c{0.7, 0.5, 0.2, 80 * kDeg, 20 * kDeg};
  SolverSettings gauss = solver(SolverKind::kNewton), clamped = gauss;
  clamped.psd_model = HessianModel::kEigenClamped;
  const Positions guess = hermiteGuess(lattice, c);
  const SolveResult a = minimize(lattice, c.fixedMasses(lattice), guess, gauss);
  const SolveResult b = minimize(lattice, c.fixedMasses(lattice), guess, clamped);
  ASSERT_TRUE(a.converged() && b.converged());
  EXPECT_NEAR(a.energy, b.energy, 1e-9 * a.energy);
  SolverSettings exact = gauss;
  exact.psd_model = HessianModel::kExact;
  EXPECT_FALSE(exact.validate().ok());
}

// Continuation along an edge: starting from the answer for a nearby constraint costs fewer
// iterations than the Hermite guess, and starting from the answer itself costs none.
TEST(Solvers, WarmStartFromANearbyShape) {
  const Lattice lattice = defaultPipe();
  const PipeConstraint a{0.8, 0.4, 0.0, 60 * kDeg, 0};
  const PipeConstraint b{0.79, 0.41, 0.01, 62 * kDeg, 1 * kDeg};
  ShapeSolver solver_(lattice, solver(SolverKind::kNewton));
  const SolveResult ra = solver_.solve(a.fixedMasses(lattice), hermiteGuess(lattice, a));
  ASSERT_TRUE(ra.converged());
  const SolveResult again = solver_.solve(a.fixedMasses(lattice), ra.positions);
  EXPECT_EQ(again.iterations, 0);
  const SolveResult cold = solver_.solve(b.fixedMasses(lattice), hermiteGuess(lattice, b));
  const SolveResult warm = solver_.solve(b.fixedMasses(lattice), ra.positions);
  ASSERT_TRUE(cold.converged() && warm.converged());
  // Fewer Hessian factorizations (iterations that are not chord steps): the warm start's one
  // factorization then serves chord steps that each at least halve the force, which may be
  // more iterations than the cold solve's (measured 19 against 8) at a fraction of the cost.
  EXPECT_LT(warm.iterations - warm.chord_steps, cold.iterations - cold.chord_steps);
  EXPECT_NEAR(warm.energy, cold.energy, 1e-8 * cold.energy);
}

TEST(Solvers, SameInputGivesBitIdenticalShapes) {
  const Lattice lattice = defaultPipe();
  const PipeConstraint c{0.7, 0.5, 0.2, 80 * kDeg, 20 * kDeg};
  for (SolverKind kind : {SolverKind::kNewton, SolverKind::kConjugateGradient}) {
    const SolveResult r1 =
        minimize(lattice, c.fixedMasses(lattice), hermiteGuess(lattice, c), solver(kind));
    const SolveResult r2 =
        minimize(lattice, c.fixedMasses(lattice), hermiteGuess(lattice, c), solver(kind));
    EXPECT_EQ(r1.iterations, r2.iterations);
    EXPECT_TRUE((r1.positions.array() == r2.positions.array()).all());
  }
}

TEST(Solvers, StartOutsideTheDomainIsReportedNotPropagated) {
  const Lattice lattice = defaultPipe();
  const PipeConstraint c = PipeConstraint::rest(lattice);
  Positions start = lattice.rest();
  start.row(lattice.index(5, 1, 1)) = start.row(lattice.index(5, 1, 0));  // two masses coincide
  const SolveResult r =
      minimize(lattice, c.fixedMasses(lattice), start, solver(SolverKind::kNewton));
  EXPECT_EQ(r.status, SolveStatus::kInvalidStart);
  EXPECT_FALSE(std::isnan(r.energy));
}

TEST(Solvers, IterationCapIsHonoured) {
  const Lattice lattice = defaultPipe();
  const PipeConstraint c{0.7, 0.5, 0.2, 80 * kDeg, 20 * kDeg};
  SolverSettings s = solver(SolverKind::kConjugateGradient);
  s.max_iterations = 3;
  const SolveResult r = minimize(lattice, c.fixedMasses(lattice), hermiteGuess(lattice, c), s);
  EXPECT_EQ(r.status, SolveStatus::kIterationLimit);
  EXPECT_EQ(r.iterations, 3);
  EXPECT_TRUE(std::isfinite(r.energy));
}

TEST(Solvers, SettingsAreValidated) {
  SolverSettings s;
  s.tolerance = 0.0;
  EXPECT_FALSE(s.validate().ok());
  s.tolerance = std::nan("");
  EXPECT_FALSE(s.validate().ok());
  s.tolerance = 1e-6;
  s.max_iterations = -1;
  EXPECT_FALSE(s.validate().ok());
  EXPECT_FALSE(solverKindFromString("bfgs").ok());
  EXPECT_TRUE(solverKindFromString("cg").ok());
}

}  // namespace
}  // namespace defvol

namespace defvol {
namespace {

// The structured projection of the angular Hessian (2×2 + 4×4 blocks in the spring's own frame)
// must equal clamping the eigenvalues of the full 6×6 Hessian, on random angles on both sides of
// the ζ threshold. 1e-9 relative leaves room for the two eigensolvers' round-off (seen: 6e-12).
TEST(Projection, StructuredEqualsFullEigenClamp) {
  std::mt19937 rng(3);
  std::normal_distribution<double> normal(0.0, 1.0);
  int checked = 0;
  for (int t = 0; t < 2000; ++t) {
    Eigen::Vector3d u(normal(rng), normal(rng), normal(rng));
    Eigen::Vector3d v(normal(rng), normal(rng), normal(rng));
    if (t % 2)
      v = 0.3 * v + u;  // sharper angles, c² above ζ
    const double zeta = t % 3 ? 0.5 : 0.05;
    const bool smooth = t % 4 < 2;  // both forms of Eq. 11 (k_extra 1 J or 3 J)
    const double k_extra = smooth ? 3.0 : 1.0;
    detail::Matrix6d exact, projected;
    if (!std::isfinite(detail::angularTerm(u, v, 2.0, k_extra, zeta, smooth, nullptr, &exact,
                                           HessianModel::kExact)))
      continue;
    detail::angularTerm(u, v, 2.0, k_extra, zeta, smooth, nullptr, &projected,
                        HessianModel::kEigenClamped);
    Eigen::SelfAdjointEigenSolver<detail::Matrix6d> eig(exact);
    const detail::Matrix6d clamped = eig.eigenvectors() *
                                     eig.eigenvalues().cwiseMax(0.0).asDiagonal() *
                                     eig.eigenvectors().transpose();
    EXPECT_LE((clamped - projected).norm(), 1e-9 * exact.norm());
    ++checked;
  }
  EXPECT_GT(checked, 1900);
}

// ---------------------------------------------------------------------------------------------
// Resolution: the same physical cable (cable_frame's: 1.55 m, 0.06 m section, E 2 MPa) at
// 32×3×3 and refined along its length to 63×3×3, so that station i of the first is station 2i
// of the second.

Lattice cable(int nx, bool paper) {
  LatticeSettings s = paper ? LatticeSettings::paper() : LatticeSettings{};
  s.dims = {nx, 3, 3};
  s.spacing = LatticeSettings::spacingForSize(s.dims, {1.55, 0.06, 0.06});
  s.material = materialFromYoungPoisson(2e6, 0.3).value();
  return Lattice::create(s).value();
}

Eigen::Vector3d stationCentre(const Lattice& lattice, const Positions& X, int i) {
  Eigen::Vector3d c = Eigen::Vector3d::Zero();
  for (int m : lattice.face(i))
    c += X.row(m).transpose();
  return c / static_cast<double>(lattice.face(i).size());
}

struct Refined {
  double energy_coarse = 0.0, energy_fine = 0.0;
  double centre_gap = 0.0;  ///< largest distance between matching stations' centres [m]
};

Refined solveAtBothResolutions(const PipeConstraint& c, bool paper) {
  const Lattice coarse = cable(32, paper), fine = cable(63, paper);
  const SolveResult a = minimize(coarse, c.fixedMasses(coarse), hermiteGuess(coarse, c));
  const SolveResult b = minimize(fine, c.fixedMasses(fine), hermiteGuess(fine, c));
  EXPECT_TRUE(a.converged() && b.converged()) << toString(a.status) << " " << toString(b.status);
  Refined r{a.energy, b.energy, 0.0};
  for (int i = 0; i < coarse.nx(); ++i)
    r.centre_gap = std::max(
        r.centre_gap,
        (stationCentre(coarse, a.positions, i) - stationCentre(fine, b.positions, 2 * i)).norm());
  return r;
}

// cable_frame's goal, a 90° bend through the window: the refined cable's centre line lies
// within 2 % of the section of the coarse one's (measured 0.7 %) and its energy within 15 %
// (measured 12 % lower: the opposite quadrants also measure the angle between a spring and the
// cross-section it arrives at, which a bend turns by κ·lx/2 at each end, a parasitic shear
// energy of O(lx²) that refining shrinks fourfold).
TEST(Resolution, RefinedCableBendsTheSameWay) {
  const Refined r = solveAtBothResolutions({0.75, 0.9, 0.0, 90 * kDeg, 0}, false);
  EXPECT_LT(r.centre_gap, 0.02 * 0.06);
  EXPECT_NEAR(r.energy_fine, r.energy_coarse, 0.15 * r.energy_coarse);
}

// A tight bend (B's centre 0.56 m from A, turned 153°): the paper's spring set folds the refined
// cable into two hinged stations at half the energy of the coarse cable's smooth bend (measured
// 37.5 J against 75.3 J), the diagnosis behind AngularSpringSet; the default set bends both
// smoothly, within 15 % in energy (measured 90.8 J and 79.8 J) and 5 % of the section.
TEST(Resolution, PaperSpringSetFoldsWhenRefined) {
  const PipeConstraint tight{0.273, 0.486, 0.008, 152.8 * kDeg, -34.7 * kDeg};
  const Refined paper = solveAtBothResolutions(tight, true);
  EXPECT_LT(paper.energy_fine, 0.6 * paper.energy_coarse);
  const Refined ours = solveAtBothResolutions(tight, false);
  EXPECT_NEAR(ours.energy_fine, ours.energy_coarse, 0.15 * ours.energy_coarse);
  EXPECT_LT(ours.centre_gap, 0.05 * 0.06);
}

}  // namespace
}  // namespace defvol
