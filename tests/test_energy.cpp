// The lattice energy (docs/model.md "Energy", paper §2.2 Eq. 5-11): the spring constants against
// the continuum energies they were fitted to, the rest shape, invariance under rigid motions,
// analytic derivatives against finite differences, the projected Hessian, the energy's domain,
// and how the energy scales with the lattice's size.

#include <gtest/gtest.h>

#include <Eigen/Dense>
#include <Eigen/Eigenvalues>
#include <Eigen/Geometry>
#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <functional>
#include <limits>
#include <random>
#include <vector>

#include "body/energy.h"
#include "body/lattice.h"
#include "body/material.h"
#include "body/spring_terms.h"
#include "solve/reduced_hessian.h"

namespace defvol {
namespace {

constexpr double kInfinity = std::numeric_limits<double>::infinity();

// A rubber-like material. ν = 0.3 rather than 0 so that λ ≠ 0 and every term of Eq. 6, 7 and 9
// that carries λ is exercised (with ν = 0 a mix-up of λ/2 and λ would go unnoticed).
Material testMaterial() {
  auto m = materialFromYoungPoisson(1e6, 0.3);
  EXPECT_TRUE(m.ok());
  return m.value();
}

// `paper`: the paper's angular spring set and Eq. 11 as printed (LatticeSettings::paper()),
// otherwise the default model (opposite quadrants, scaled smooth Eq. 11).
Lattice makeLattice(std::array<int, 3> dims, std::array<double, 3> spacing, double zeta = 0.5,
                    Material material = testMaterial(), bool paper = false) {
  LatticeSettings s = paper ? LatticeSettings::paper() : LatticeSettings{};
  s.dims = dims;
  s.spacing = spacing;
  s.material = material;
  s.springs.zeta = zeta;
  auto lattice = Lattice::create(s);
  EXPECT_TRUE(lattice.ok()) << (lattice.ok() ? "" : lattice.error().message);
  return std::move(lattice).value();
}

// Uniform in [lo, hi) straight from the engine's 32-bit output: std::uniform_real_distribution's
// algorithm is implementation-defined, this keeps the shapes identical on every standard library.
double uniform(std::mt19937& rng, double lo, double hi) {
  return lo + (hi - lo) * (static_cast<double>(rng()) / 4294967296.0);
}

double minSpacing(const Lattice& lattice) {
  const auto& l = lattice.spacing();
  return std::min({l[0], l[1], l[2]});
}

// The rest shape mapped point by point through gamma (the paper's deformations γ, Eq. 5 and 8).
Positions mapRest(const Lattice& lattice,
                  const std::function<Eigen::Vector3d(const Eigen::Vector3d&)>& gamma) {
  Positions X = lattice.rest();
  for (int m = 0; m < X.rows(); ++m)
    X.row(m) = gamma(X.row(m).transpose()).transpose();
  return X;
}

// Every coordinate moved by up to ±amplitude·(smallest spacing).
void perturb(std::mt19937& rng, double amplitude, const Lattice& lattice, Positions& X) {
  const double h = amplitude * minSpacing(lattice);
  for (int m = 0; m < X.rows(); ++m)
    for (int a = 0; a < 3; ++a)
      X(m, a) += uniform(rng, -h, h);
}

Positions perturbedRest(const Lattice& lattice, std::mt19937& rng, double amplitude) {
  Positions X = lattice.rest();
  perturb(rng, amplitude, lattice, X);
  return X;
}

// cos² θ of every angular spring, computed here from the positions (not by body/).
std::vector<double> angularCos2(const Lattice& lattice, const Positions& X) {
  std::vector<double> out;
  for (const auto& s : lattice.angularSprings()) {
    const Eigen::Vector3d u = X.row(s.a) - X.row(s.p);
    const Eigen::Vector3d v = X.row(s.b) - X.row(s.p);
    const double c = u.dot(v) / (u.norm() * v.norm());
    out.push_back(c * c);
  }
  return out;
}

// Σ over angular springs with c² > ζ of Eq. 11's (c² − ζ)/(1 − c²).
double extraBendingEnergy(const Lattice& lattice, const Positions& X) {
  double e = 0.0;
  for (double c2 : angularCos2(lattice, X))
    if (c2 > lattice.zeta())
      e += (c2 - lattice.zeta()) / (1.0 - c2);
  return e;
}

// Shortest straight-spring edge of the shape: bounds how fast an FD step moves an angle.
double shortestEdge(const Lattice& lattice, const Positions& X) {
  double out = kInfinity;
  for (const auto& s : lattice.straightSprings())
    out = std::min(out, (X.row(s.q) - X.row(s.p)).norm());
  return out;
}

// Central differences of the energy, one coordinate at a time.
Positions fdGradient(const Lattice& lattice, const Positions& X, double h) {
  Positions G(X.rows(), 3);
  Positions Y = X;
  for (int m = 0; m < X.rows(); ++m)
    for (int a = 0; a < 3; ++a) {
      Y(m, a) = X(m, a) + h;
      const double ep = energy(lattice, Y);
      Y(m, a) = X(m, a) - h;
      const double em = energy(lattice, Y);
      Y(m, a) = X(m, a);
      G(m, a) = (ep - em) / (2.0 * h);
    }
  return G;
}

// Central differences of the analytic gradient: column 3m+a is ∂G/∂X(m,a).
Eigen::MatrixXd fdHessian(const Lattice& lattice, const Positions& X, double h) {
  const int n = static_cast<int>(X.size());
  Eigen::MatrixXd H(n, n);
  Positions Y = X, Gp, Gm;
  for (int m = 0; m < X.rows(); ++m)
    for (int a = 0; a < 3; ++a) {
      Y(m, a) = X(m, a) + h;
      energyAndGradient(lattice, Y, Gp);
      Y(m, a) = X(m, a) - h;
      energyAndGradient(lattice, Y, Gm);
      Y(m, a) = X(m, a);
      H.col(3 * m + a) = (flat(Gp) - flat(Gm)) / (2.0 * h);
    }
  return H;
}

// A shape where some angular springs sit well beyond ζ = 0.1 and none near it: the rest shape
// sheared by y += 0.6 x and z += 0.2 y, then perturbed by ±2 % of a spacing. Unperturbed,
// c² = 0.36/(1.36·1.04) ≈ 0.25 for the xy angles, 0.2²/1.04 ≈ 0.038 for the yz angles and 0 for
// the xz angles; the ±2 % perturbation moves c by at most ≈ 0.04·2, keeping every c² at least
// ≈ 0.04 away from 0.1.
constexpr double kShearZeta = 0.1;
Positions shearedShape(const Lattice& lattice, std::mt19937& rng) {
  Positions X = mapRest(lattice, [](const Eigen::Vector3d& p) {
    return Eigen::Vector3d(p.x(), p.y() + 0.6 * p.x(), p.z() + 0.2 * p.y());
  });
  perturb(rng, 0.02, lattice, X);
  return X;
}

// Checks the premise of an FD test on a shape whose energy has Eq. 11's kink at c² = ζ (the
// energy's gradient jumps there): some springs lie beyond ζ, so the extra term is exercised, and
// none lies within reach of the FD step. Moving one coordinate by h moves an edge of length ≥ e
// by h, which turns c by at most h/e per edge, 2h/e in all, and c² by at most 2|c|·2h/e ≤ 4h/e;
// a margin of 10h/e leaves room for that bound.
void expectClearOfKink(const Lattice& lattice, const Positions& X, double h) {
  const std::vector<double> c2 = angularCos2(lattice, X);
  const double margin = 10.0 * h / shortestEdge(lattice, X);
  int beyond = 0;
  double closest = kInfinity;
  for (double c : c2) {
    if (c > lattice.zeta())
      ++beyond;
    closest = std::min(closest, std::abs(c - lattice.zeta()));
  }
  EXPECT_GT(beyond, 0) << "no angular spring exercises Eq. 11";
  EXPECT_GT(closest, margin) << "an angular spring sits on Eq. 11's kink";
}

double maxAbs(const Positions& G) {
  return G.cwiseAbs().maxCoeff();
}

// ---------------------------------------------------------------------------------------------
// Eq. 5-7: simple stretch.

// Spacings all distinct so that a spring constant built from the wrong axes shows up.
constexpr std::array<double, 3> kBoxSpacing{0.1, 0.2, 0.3};

// Lattice energy of the 2×2×2 lattice stretched along `axis` by 1 + a.
double oneBoxStretchEnergy(const Lattice& lattice, int axis, double a) {
  const Positions X = mapRest(lattice, [&](Eigen::Vector3d p) {
    p[axis] *= 1.0 + a;
    return p;
  });
  return energy(lattice, X);
}

TEST(EnergyStretch, OneBoxIsFourTimesTheSquareTermOfEq6) {
  for (bool paper : {true, false}) {
    SCOPED_TRACE(paper ? "paper's spring set" : "opposite quadrants");
    const Lattice lattice = makeLattice({2, 2, 2}, kBoxSpacing, 0.5, testMaterial(), paper);
    // The derivation below counts springs: 3 axes × 4 straight springs, 3 axis pairs × 2 angles
    // (the paper's set; twice that with the opposite quadrants, none of which a stretch loads).
    ASSERT_EQ(lattice.straightSprings().size(), 12u);
    ASSERT_EQ(lattice.angularSprings().size(), paper ? 6u : 12u);
    const Material mat = lattice.settings().material;
    const double volume = kBoxSpacing[0] * kBoxSpacing[1] * kBoxSpacing[2];
    const double stiffness = mat.lambda / 2.0 + mat.mu;

    for (int axis = 0; axis < 3; ++axis) {
      SCOPED_TRACE(testing::Message() << "stretch along axis " << axis);
      // γ scales coordinate `axis` by 1 + a. Springs along the other two axes keep their length
      // and every angle stays square (c = 0), so only the 4 springs along `axis` (one per corner
      // of the 2×2 cross-section) carry energy, each Eq. 7:
      //   (l_b l_c / l_a)(μ + λ/2)(a l_a)² = l_x l_y l_z (λ/2 + μ) a²,
      // exactly the a² term of the paper's one-box energy, Eq. 6. The paper gives each box only
      // the springs at its base corner; the model keeps a spring between every neighbour pair, so
      // the box's three other edges along `axis` (base springs of boxes this lattice does not
      // have) add theirs: the single box's energy is exactly 4 times the a² term. (In a long
      // lattice the edges are shared and the ratio tends to 1; see the next test.)
      auto expected = [&](double a) { return 4.0 * volume * stiffness * a * a; };
      // Eq. 6 in full, with the a³ and a⁴ terms the paper dropped to get a constant k₁.
      auto eq6 = [&](double a) {
        return volume * stiffness * (0.25 * a * a * a * a + a * a * a + a * a);
      };
      for (double a : {1e-4, -1e-4, 1e-2}) {
        // Hookean springs are exactly quadratic in the length change, so the relation is exact up
        // to rounding: |x_q − x_p| − l_a loses about eps/|a| ≈ 1e-12 relative to cancellation,
        // and squaring doubles that.
        EXPECT_NEAR(oneBoxStretchEnergy(lattice, axis, a), expected(a), 1e-9 * expected(a));
      }
      // Against the full Eq. 6 the relative error is −(a + a²/4)/(1 + a + a²/4) ≈ −a: first
      // order in a, shrinking tenfold when a does.
      auto relError = [&](double a) {
        return std::abs(oneBoxStretchEnergy(lattice, axis, a) / (4.0 * eq6(a)) - 1.0);
      };
      const double err4 = relError(1e-4), err5 = relError(1e-5);
      EXPECT_LT(err4, 1e-3);
      EXPECT_NEAR(err4 / err5, 10.0, 0.5);
    }
  }
}

TEST(EnergyStretch, LatticeHasOneSpringPerNeighbourPair) {
  // In an nx × ny × nz lattice a stretch along x loads the (nx−1)·ny·nz x-springs, each with the
  // a² term of Eq. 6, while the lattice has (nx−1)(ny−1)(nz−1) boxes: the model's energy is
  // ny nz / ((ny−1)(nz−1)) times the continuum's, the surplus coming from the boundary springs.
  const std::array<int, 3> dims{5, 4, 3};
  const Lattice lattice = makeLattice(dims, kBoxSpacing);
  const Material mat = lattice.settings().material;
  const double volume = kBoxSpacing[0] * kBoxSpacing[1] * kBoxSpacing[2];
  const double a = 1e-3;
  for (int axis = 0; axis < 3; ++axis) {
    SCOPED_TRACE(testing::Message() << "stretch along axis " << axis);
    const int springs = (dims[axis] - 1) * dims[(axis + 1) % 3] * dims[(axis + 2) % 3];
    const double expected = springs * volume * (mat.lambda / 2.0 + mat.mu) * a * a;
    // Rounding as in the one-box test: eps/a ≈ 1e-13 per spring.
    EXPECT_NEAR(oneBoxStretchEnergy(lattice, axis, a), expected, 1e-9 * expected);
  }
}

// ---------------------------------------------------------------------------------------------
// Eq. 8-10: shear.

TEST(EnergyShear, OneBoxIsTwiceTheMuSquareTermOfEq9) {
  const Lattice lattice = makeLattice({2, 2, 2}, kBoxSpacing);
  const Material mat = lattice.settings().material;
  const double volume = kBoxSpacing[0] * kBoxSpacing[1] * kBoxSpacing[2];

  // Ordered pairs: coordinate `b` gains a times coordinate `a` (Eq. 8 is a = x, b = y).
  for (int a_axis = 0; a_axis < 3; ++a_axis)
    for (int b_axis = 0; b_axis < 3; ++b_axis) {
      if (a_axis == b_axis)
        continue;
      SCOPED_TRACE(testing::Message() << "shear " << b_axis << " += a·" << a_axis);
      auto sheared = [&](double a) {
        const Positions X = mapRest(lattice, [&](Eigen::Vector3d p) {
          p[b_axis] += a * p[a_axis];
          return p;
        });
        return energy(lattice, X);
      };
      // The edges along a_axis become l_a (e_a + a e_b); the others are unchanged. So the angle
      // between the a- and b-edges has c = a/√(1+a²), c² = a²/(1+a²) (well below ζ = 0.5 here,
      // no Eq. 11 term), and every other angle stays square. A 2×2×2 lattice has 2 angular
      // springs for that axis pair (at the two masses with coordinate 0 along both axes, one per
      // value of the third coordinate), each Eq. 10: ½ l_x l_y l_z μ c². The paper's box has one,
      // with energy the μ a² term of Eq. 9, ½ l_x l_y l_z μ a²: the single box has twice it, for
      // the same reason as in the stretch test. Shear also stretches the 4 edges along a_axis to
      // l_a √(1+a²) (the paper ignores it); Eq. 7 gives each l_x l_y l_z (μ + λ/2)(√(1+a²) − 1)²,
      // fourth order in a. The model's energy is then exactly:
      auto model = [&](double a) {
        const double c2 = a * a / (1.0 + a * a);
        const double stretch =
            a * a / (std::sqrt(1.0 + a * a) + 1.0);  // √(1+a²) − 1, no cancellation
        return 2.0 * 0.5 * volume * mat.mu * c2 +
               4.0 * volume * (mat.mu + mat.lambda / 2.0) * stretch * stretch;
      };
      auto eq9Square = [&](double a) { return 0.5 * volume * mat.mu * a * a; };
      for (double a : {1e-4, -1e-3, 0.3}) {
        // Rounding: the angle is computed from a·l_a against l_a; a few eps relative.
        EXPECT_NEAR(sheared(a), model(a), 1e-9 * model(a));
      }
      // Against twice the μ a² term: the lattice energy is
      //   l_x l_y l_z μ a²/(1+a²) + l_x l_y l_z (μ + λ/2) a⁴ + O(a⁶) = l_x l_y l_z (μ a² + λ/2 a⁴)
      // up to O(a⁶), a relative error (λ / 2μ) a²: second order, so negligible at a = 1e-4
      // (≈ 1e-8), and a hundredfold smaller when a shrinks tenfold. The straight springs' share
      // (≈ (1 + λ/2μ) a² of the total) is what the paper neglected, and at a = 1e-4 it is far
      // below the 1e-6 tolerance.
      auto relError = [&](double a) { return std::abs(sheared(a) / (2.0 * eq9Square(a)) - 1.0); };
      EXPECT_LT(relError(1e-4), 1e-6);
      EXPECT_NEAR(relError(1e-2) / relError(1e-3), 100.0, 5.0);
      EXPECT_NEAR(relError(1e-3), mat.lambda / (2.0 * mat.mu) * 1e-6, 1e-2 * 1e-6);
    }
}

// ---------------------------------------------------------------------------------------------
// Rest shape.

TEST(EnergyRest, ZeroEnergyAndGradient) {
  struct Case {
    std::array<int, 3> dims;
    std::array<double, 3> spacing;
    double zeta;
  };
  // ζ = 0 too: at rest c = 0 exactly, and c² > ζ must not hold there.
  for (const Case& c :
       {Case{{21, 3, 3}, {0.05, 0.05, 0.05}, 0.5}, Case{{5, 4, 3}, {0.1, 0.2, 0.3}, 0.5},
        Case{{2, 2, 2}, {0.1, 0.2, 0.3}, 0.0}, Case{{5, 4, 3}, {0.1, 0.2, 0.3}, 0.0}}) {
    SCOPED_TRACE(testing::Message()
                 << c.dims[0] << "x" << c.dims[1] << "x" << c.dims[2] << " zeta " << c.zeta);
    const Lattice lattice = makeLattice(c.dims, c.spacing, c.zeta);
    const Positions& X = lattice.rest();
    Positions G;
    const double e = energyAndGradient(lattice, X, G);
    // Rest positions i·l etc. differ from exact multiples by rounding, a relative strain of a few
    // eps·n ≲ 1e-14: energy ≈ forceScale·l·strain² ≈ 1e-28 forceScale·l, force ≈ forceScale·strain.
    const double energy_scale = lattice.forceScale() * minSpacing(lattice);
    EXPECT_LE(e, 1e-24 * energy_scale);
    EXPECT_GE(e, 0.0);
    EXPECT_LE(energy(lattice, X), 1e-24 * energy_scale);
    EXPECT_LE(maxAbs(G), 1e-12 * lattice.forceScale());
  }
}

// ---------------------------------------------------------------------------------------------
// Rigid motions.

Eigen::Matrix3d randomRotation(std::mt19937& rng) {
  // A point drawn uniformly in the unit 4-ball, normalized, is a uniform unit quaternion.
  Eigen::Vector4d q;
  do {
    for (int i = 0; i < 4; ++i)
      q[i] = uniform(rng, -1.0, 1.0);
  } while (q.norm() > 1.0 || q.norm() < 0.1);
  return Eigen::Quaterniond(q.normalized()).toRotationMatrix();
}

TEST(EnergyRigidMotion, EnergyInvariantAndGradientRotates) {
  std::mt19937 rng(12345);
  for (const Lattice& lattice : {makeLattice({21, 3, 3}, {0.05, 0.05, 0.05}),
                                 makeLattice({5, 4, 3}, {0.1, 0.2, 0.3}, 0.1)}) {
    for (int trial = 0; trial < 5; ++trial) {
      SCOPED_TRACE(testing::Message() << lattice.nx() << "x" << lattice.ny() << "x" << lattice.nz()
                                      << " trial " << trial);
      // ±20 % of a spacing: strains and angles of order 0.1, so both spring kinds contribute,
      // and on the ζ = 0.1 lattice some angles pass ζ.
      const Positions X = perturbedRest(lattice, rng, 0.2);
      const Eigen::Matrix3d R = randomRotation(rng);
      const Eigen::RowVector3d t(uniform(rng, -2, 2), uniform(rng, -2, 2), uniform(rng, -2, 2));
      const Positions Y = (X * R.transpose()).rowwise() + t;  // row r: R x_r + t

      Positions GX, GY;
      const double eX = energyAndGradient(lattice, X, GX);
      const double eY = energyAndGradient(lattice, Y, GY);
      // Rotating and translating by ~2 m costs the edge vectors about eps·2 m / 0.01 m
      // ≈ 1e-13 relative, and the spring lengths differ from their rest lengths by ~0.1 of them.
      EXPECT_NEAR(eY, eX, 1e-10 * eX);
      EXPECT_NEAR(energy(lattice, Y), eX, 1e-10 * eX);
      // Forces are vectors: ∂E/∂y_r = R ∂E/∂x_r, i.e. row-wise GY = GX Rᵀ.
      const Positions rotated = GX * R.transpose();
      EXPECT_LE(maxAbs(GY - rotated), 1e-10 * maxAbs(GX));
    }
  }
}

// ---------------------------------------------------------------------------------------------
// Derivatives against finite differences.

// The FD step, relative to the shortest spacing. Central differences err by about
// h²|E'''|/6 (truncation) + eps|E|/h (rounding of the energy, which sums all springs). With
// lengths scaled by the spacing l, E''' ~ E'/l² and E ≲ E'·l on these shapes, so the relative
// error is ≈ (h/l)² + eps·l/h, smallest near h/l = eps^(1/3) ≈ 6e-6: 1e-5 gives ≈ 1e-10 + 2e-11,
// four orders below the 1e-6 tolerance.
constexpr double kRelativeStep = 1e-5;

struct DerivativeCase {
  const char* name;
  std::array<int, 3> dims;
  std::array<double, 3> spacing;
  double zeta;
  bool sheared;  // shearedShape (angles beyond ζ) instead of a ±10 % perturbation of the rest
  bool paper;    // the paper's spring set and Eq. 11, else the default (smooth scaled Eq. 11)
};

const DerivativeCase kDerivativeCases[] = {
    {"pipe 21x3x3 perturbed", {21, 3, 3}, {0.05, 0.05, 0.05}, 0.5, false, false},
    {"block 5x4x3 perturbed", {5, 4, 3}, {0.1, 0.2, 0.3}, 0.5, false, false},
    {"pipe 21x3x3 sheared past zeta", {21, 3, 3}, {0.05, 0.05, 0.05}, kShearZeta, true, false},
    {"block 5x4x3 sheared past zeta", {5, 4, 3}, {0.1, 0.2, 0.3}, kShearZeta, true, false},
    {"paper: pipe 21x3x3 perturbed", {21, 3, 3}, {0.05, 0.05, 0.05}, 0.5, false, true},
    {"paper: block 5x4x3 perturbed", {5, 4, 3}, {0.1, 0.2, 0.3}, 0.5, false, true},
    {"paper: pipe 21x3x3 sheared past zeta",
     {21, 3, 3},
     {0.05, 0.05, 0.05},
     kShearZeta,
     true,
     true},
    {"paper: block 5x4x3 sheared past zeta", {5, 4, 3}, {0.1, 0.2, 0.3}, kShearZeta, true, true},
};

Positions derivativeShape(const Lattice& lattice, const DerivativeCase& c, std::mt19937& rng) {
  return c.sheared ? shearedShape(lattice, rng) : perturbedRest(lattice, rng, 0.1);
}

TEST(EnergyGradient, MatchesCentralDifferences) {
  for (const DerivativeCase& c : kDerivativeCases) {
    const Lattice lattice = makeLattice(c.dims, c.spacing, c.zeta, testMaterial(), c.paper);
    const double h = kRelativeStep * minSpacing(lattice);
    for (std::uint32_t seed : {1u, 2u, 3u}) {
      SCOPED_TRACE(testing::Message() << c.name << " seed " << seed);
      std::mt19937 rng(seed);
      const Positions X = derivativeShape(lattice, c, rng);
      if (c.sheared)
        expectClearOfKink(lattice, X, h);
      Positions G;
      const double e = energyAndGradient(lattice, X, G);
      ASSERT_TRUE(std::isfinite(e));
      const Positions fd = fdGradient(lattice, X, h);
      EXPECT_LE(maxAbs(fd - G), 1e-6 * maxAbs(G));
    }
  }
}

TEST(EnergyHessian, MatchesDifferencesOfTheGradient) {
  for (const DerivativeCase& c : kDerivativeCases) {
    const Lattice lattice = makeLattice(c.dims, c.spacing, c.zeta, testMaterial(), c.paper);
    const double h = kRelativeStep * minSpacing(lattice);
    for (std::uint32_t seed : {4u, 5u}) {
      SCOPED_TRACE(testing::Message() << c.name << " seed " << seed);
      std::mt19937 rng(seed);
      const Positions X = derivativeShape(lattice, c, rng);
      if (c.sheared)
        expectClearOfKink(lattice, X, h);
      const Eigen::MatrixXd H(hessian(lattice, X, HessianModel::kExact));
      ASSERT_EQ(H.rows(), X.size());
      ASSERT_EQ(H.cols(), X.size());
      // Same step as for the gradient: the error analysis is the same one derivative up.
      const Eigen::MatrixXd fd = fdHessian(lattice, X, h);
      EXPECT_LE((fd - H).cwiseAbs().maxCoeff(), 1e-6 * H.cwiseAbs().maxCoeff());
    }
  }
}

// Compressed to 85 % and bent onto an arc in the xy plane (the inner fibres compressed more):
// compressed straight springs have a negative transverse stiffness and bent angles a negative
// curvature of Eq. 10 in some directions, so the exact Hessian is indefinite.
Positions compressedBentShape(const Lattice& lattice) {
  const double radius = 0.6 * lattice.length();
  return mapRest(lattice, [&](const Eigen::Vector3d& p) {
    const double phi = 0.85 * p.x() / radius;
    return Eigen::Vector3d((radius - p.y()) * std::sin(phi),
                           radius - (radius - p.y()) * std::cos(phi), p.z());
  });
}

TEST(EnergyHessian, ExactHessianMatchesDifferencesUnderCompression) {
  const Lattice lattice = makeLattice({5, 4, 3}, {0.1, 0.2, 0.3}, kShearZeta);
  const Positions X = compressedBentShape(lattice);
  const double h = kRelativeStep * minSpacing(lattice);
  const Eigen::MatrixXd H(hessian(lattice, X));
  const Eigen::MatrixXd fd = fdHessian(lattice, X, h);
  EXPECT_LE((fd - H).cwiseAbs().maxCoeff(), 1e-6 * H.cwiseAbs().maxCoeff());
}

TEST(EnergyHessian, IsSymmetric) {
  std::mt19937 rng(6);
  for (const DerivativeCase& c : kDerivativeCases) {
    SCOPED_TRACE(c.name);
    const Lattice lattice = makeLattice(c.dims, c.spacing, c.zeta);
    const Positions X = derivativeShape(lattice, c, rng);
    for (HessianModel model :
         {HessianModel::kExact, HessianModel::kEigenClamped, HessianModel::kGaussNewton}) {
      const Eigen::MatrixXd H(hessian(lattice, X, model));
      // Mirrored entries are the same sums of the same products taken in a different order (and
      // the projection's V Λ Vᵀ is symmetric only up to rounding): a few eps of the largest entry.
      EXPECT_LE((H - H.transpose()).cwiseAbs().maxCoeff(), 1e-13 * H.cwiseAbs().maxCoeff())
          << toString(model);
    }
  }
}

double smallestEigenvalue(const Eigen::MatrixXd& H) {
  Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd> eig(H, Eigen::EigenvaluesOnly);
  return eig.eigenvalues()(0);
}

double spectralNorm(const Eigen::MatrixXd& H) {
  Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd> eig(H, Eigen::EigenvaluesOnly);
  return eig.eigenvalues().cwiseAbs().maxCoeff();
}

TEST(EnergyHessian, ProjectedIsPositiveSemidefiniteWhereExactIsNot) {
  for (const Lattice& lattice : {makeLattice({21, 3, 3}, {0.05, 0.05, 0.05}),
                                 makeLattice({5, 4, 3}, {0.1, 0.2, 0.3}, kShearZeta)}) {
    SCOPED_TRACE(testing::Message() << lattice.nx() << "x" << lattice.ny() << "x" << lattice.nz());
    const Positions X = compressedBentShape(lattice);
    const Eigen::MatrixXd exact(hessian(lattice, X, HessianModel::kExact));
    const double norm = spectralNorm(exact);
    // The premise: this shape really makes the exact Hessian indefinite, by a clear margin.
    EXPECT_LT(smallestEigenvalue(exact), -1e-4 * norm);
    for (HessianModel model : {HessianModel::kEigenClamped, HessianModel::kGaussNewton}) {
      const Eigen::MatrixXd projected(hessian(lattice, X, model));
      // A sum of semidefinite spring Hessians: semidefinite up to the rounding of each spring's
      // eigendecomposition, a few eps of the norm; 1e-9 leaves a wide berth.
      EXPECT_GE(smallestEigenvalue(projected), -1e-9 * norm) << toString(model);
    }
  }
}

TEST(EnergyHessian, ProjectedEqualsExactAtRest) {
  for (const Lattice& lattice : {makeLattice({21, 3, 3}, {0.05, 0.05, 0.05}),
                                 makeLattice({5, 4, 3}, {0.1, 0.2, 0.3}, 0.0)}) {
    SCOPED_TRACE(testing::Message() << lattice.nx() << "x" << lattice.ny() << "x" << lattice.nz());
    // At rest every spring's Hessian is semidefinite already (unstretched springs, square
    // angles), so projecting changes nothing beyond rounding: the rest positions' rounding makes
    // some 1 − rest/l a tiny negative, which the projection clamps, and rank-deficient blocks go
    // through an eigendecomposition; both are a few eps of the largest entry.
    // Gauss–Newton drops g'(c)∇²c, which vanishes at rest with c = 0 and g'(0) = 0.
    const Eigen::MatrixXd exact(hessian(lattice, lattice.rest(), HessianModel::kExact));
    for (HessianModel model : {HessianModel::kEigenClamped, HessianModel::kGaussNewton}) {
      const Eigen::MatrixXd projected(hessian(lattice, lattice.rest(), model));
      EXPECT_LE((projected - exact).cwiseAbs().maxCoeff(), 1e-12 * exact.cwiseAbs().maxCoeff())
          << toString(model);
    }
    // And the rest shape is a minimum: the exact Hessian is semidefinite there.
    EXPECT_GE(smallestEigenvalue(exact), -1e-9 * spectralNorm(exact));
  }
}

// ---------------------------------------------------------------------------------------------
// Domain.

TEST(EnergyDomain, EnergyEqualsEnergyAndGradientValue) {
  std::mt19937 rng(7);
  for (const DerivativeCase& c : kDerivativeCases) {
    SCOPED_TRACE(c.name);
    const Lattice lattice = makeLattice(c.dims, c.spacing, c.zeta);
    for (const Positions& X :
         {lattice.rest(), derivativeShape(lattice, c, rng), compressedBentShape(lattice)}) {
      Positions G;
      // The same terms summed in the same order; allow a few ulps for a compiler that
      // contracts differently in the two loops.
      EXPECT_DOUBLE_EQ(energy(lattice, X), energyAndGradient(lattice, X, G));
    }
  }
}

void expectPlusInfinity(const Lattice& lattice, const Positions& X) {
  const double e = energy(lattice, X);
  Positions G;
  const double eg = energyAndGradient(lattice, X, G);
  EXPECT_FALSE(std::isnan(e));
  EXPECT_FALSE(std::isnan(eg));
  EXPECT_EQ(e, kInfinity);
  EXPECT_EQ(eg, kInfinity);
}

TEST(EnergyDomain, CoincidentNeighboursGiveInfinity) {
  const Lattice lattice = makeLattice({5, 4, 3}, {0.1, 0.2, 0.3});
  std::mt19937 rng(8);
  const Positions base = perturbedRest(lattice, rng, 0.05);
  // An interior x-neighbour pair (several springs and angles meet there), a y pair, and the
  // x-spring at the corner (0, ny−1, nz−1), which starts no angular spring: only the straight
  // term sees the zero length there.
  const std::pair<std::array<int, 3>, std::array<int, 3>> pairs[] = {
      {{1, 1, 1}, {2, 1, 1}}, {{2, 1, 0}, {2, 2, 0}}, {{0, 3, 2}, {1, 3, 2}}};
  for (const auto& [p, q] : pairs) {
    Positions X = base;
    X.row(lattice.index(q[0], q[1], q[2])) = X.row(lattice.index(p[0], p[1], p[2]));
    SCOPED_TRACE(testing::Message() << "mass " << lattice.index(q[0], q[1], q[2]));
    expectPlusInfinity(lattice, X);
  }
}

TEST(EnergyDomain, CollapsedAngleGivesInfinity) {
  const Lattice lattice = makeLattice({5, 4, 3}, {0.1, 0.2, 0.3});
  const int p = lattice.index(1, 1, 1);
  const int px = lattice.index(2, 1, 1), py = lattice.index(1, 2, 1);
  for (double along : {0.5, -0.5}) {
    SCOPED_TRACE(testing::Message() << "y-neighbour moved to " << along << " of the x-edge");
    // The y-edge at p folded onto the x-edge (c = 1) or opposite it (c = −1): c² = 1 exactly.
    // Both edges stay non-zero and no two masses coincide, so only Eq. 11's 1/(1 − c²) blows up.
    Positions X = lattice.rest();
    X.row(py) = X.row(p) + along * (X.row(px) - X.row(p));
    const auto c2 = angularCos2(lattice, X);
    ASSERT_DOUBLE_EQ(*std::max_element(c2.begin(), c2.end()), 1.0);
    expectPlusInfinity(lattice, X);
  }
}

// ---------------------------------------------------------------------------------------------
// Scale.

// The same lattice with every spacing multiplied by s, and the shape multiplied by s with it.
// Strains and angles are unchanged. Eq. 7's constant (l_b l_c / l_a)(μ + λ/2) grows as s and the
// squared length change as s², so the straight energy grows as s³; Eq. 10's ½ l_x l_y l_z μ c²
// grows as s³ too (both are energy density × volume). Eq. 11's extra term carries no length and
// does not scale at all. Gradients (energy per length) then scale as s², Hessians as s.
// Built from the lattice's own rest shape and spacing, so on the scaled lattice it is s times the
// unit lattice's shape (up to rounding).
Positions stretchedShape(const Lattice& lattice) {
  // Stretched 3 % along x, sheared a little, perturbed ±5 %: same seed at every scale.
  std::mt19937 rng(9);
  Positions X = mapRest(lattice, [](const Eigen::Vector3d& p) {
    return Eigen::Vector3d(1.03 * p.x(), p.y() + 0.1 * p.x(), p.z());
  });
  perturb(rng, 0.05, lattice, X);
  return X;
}

TEST(EnergyScale, StretchedShapeScalesWithVolume) {
  const std::array<double, 3> spacing{0.05, 0.04, 0.03};
  const Lattice unit = makeLattice({7, 3, 3}, spacing);
  const Positions X1 = stretchedShape(unit);
  // Premise: no angle reaches ζ, so every term scales as s³.
  const auto c2 = angularCos2(unit, X1);
  ASSERT_LT(*std::max_element(c2.begin(), c2.end()), unit.zeta());
  Positions G1;
  const double e1 = energyAndGradient(unit, X1, G1);
  const Eigen::MatrixXd H1(hessian(unit, X1));
  ASSERT_GT(e1, 0.0);

  for (double s : {1e3, 1e-3}) {
    SCOPED_TRACE(testing::Message() << "scale " << s);
    const Lattice scaled = makeLattice({7, 3, 3}, {s * spacing[0], s * spacing[1], s * spacing[2]});
    const Positions Xs = stretchedShape(scaled);
    Positions Gs;
    const double es = energyAndGradient(scaled, Xs, Gs);
    // Multiplying by s = 10^±3 (not a power of two) rounds every coordinate once; the strains
    // (≈ 0.03) keep that to ≈ eps/0.03 relative in the energy.
    EXPECT_NEAR(es, s * s * s * e1, 1e-10 * s * s * s * e1);
    EXPECT_LE(maxAbs(Gs - s * s * G1), 1e-9 * s * s * maxAbs(G1));
    const Eigen::MatrixXd Hs(hessian(scaled, Xs));
    EXPECT_LE((Hs - s * H1).cwiseAbs().maxCoeff(), 1e-9 * s * H1.cwiseAbs().maxCoeff());
  }
}

// The paper's Eq. 11, as printed (LatticeSettings::paper()).
TEST(EnergyScale, ExtraBendingTermDoesNotScale) {
  // Cells of 1-2 cm (volume 3e-6 m³, so μ·volume ≈ 1 J) so that at s = 1 the elastic energy and
  // Eq. 11's dimensionless extra term are of similar size; ζ = 0.1 and the sheared shape put the
  // xy angles beyond ζ. Then E(s) = s³ (E(1) − B) + B with B the extra term, computed here.
  const std::array<double, 3> spacing{0.02, 0.015, 0.01};
  const Lattice unit = makeLattice({5, 3, 3}, spacing, kShearZeta, testMaterial(), true);
  std::mt19937 rng1(10);
  const Positions X1 = shearedShape(unit, rng1);
  const double extra = extraBendingEnergy(unit, X1);
  const double e1 = energy(unit, X1);
  ASSERT_GT(extra, 0.0);
  const double elastic = e1 - extra;
  ASSERT_GT(elastic, 0.0);
  // The premise that makes the test sensitive at both scales: neither part dwarfs the other.
  EXPECT_GT(extra / elastic, 1e-2);
  EXPECT_LT(extra / elastic, 1e2);

  for (double s : {1e3, 1e-3}) {
    SCOPED_TRACE(testing::Message() << "scale " << s);
    const Lattice scaled = makeLattice({5, 3, 3}, {s * spacing[0], s * spacing[1], s * spacing[2]},
                                       kShearZeta, testMaterial(), true);
    std::mt19937 rng(10);
    const Positions Xs = shearedShape(scaled, rng);
    const double expected = s * s * s * elastic + extra;
    // At s = 1e3 the elastic part dominates (×1e9) and at s = 1e-3 the extra part does (the
    // elastic part shrinks ×1e-9): each scale checks one part's law, to rounding (≈ 1e-13).
    EXPECT_NEAR(energy(scaled, Xs), expected, 1e-10 * expected);
  }
}

// The default model weights Eq. 11 by the angular spring's own constant (ExtraBending::kScaled):
// with angles beyond ζ, every term is energy density × volume, so the whole energy grows as s³.
TEST(EnergyScale, ScaledExtraBendingScalesWithVolume) {
  const std::array<double, 3> spacing{0.02, 0.015, 0.01};
  const Lattice unit = makeLattice({5, 3, 3}, spacing, kShearZeta);
  std::mt19937 rng1(10);
  const Positions X1 = shearedShape(unit, rng1);
  const auto c2 = angularCos2(unit, X1);
  ASSERT_GT(*std::max_element(c2.begin(), c2.end()), unit.zeta());  // the extra term is on
  const double e1 = energy(unit, X1);
  for (double s : {1e3, 1e-3}) {
    SCOPED_TRACE(testing::Message() << "scale " << s);
    const Lattice scaled =
        makeLattice({5, 3, 3}, {s * spacing[0], s * spacing[1], s * spacing[2]}, kShearZeta);
    std::mt19937 rng(10);
    const Positions Xs = shearedShape(scaled, rng);
    EXPECT_NEAR(energy(scaled, Xs), s * s * s * e1, 1e-10 * s * s * s * e1);
  }
}

// The two opposite quadrants at half the constant each hold the same energy as the paper's one
// quadrant for any affine shear below ζ (every angle of a plane then has the same c²), and the
// same rest stiffness.
TEST(EnergyShear, OppositeQuadrantsMatchThePaperUnderUniformShear) {
  const Lattice ours = makeLattice({6, 4, 3}, {0.05, 0.03, 0.02});
  const Lattice paper = makeLattice({6, 4, 3}, {0.05, 0.03, 0.02}, 0.5, testMaterial(), true);
  ASSERT_EQ(ours.angularSprings().size(), 2 * paper.angularSprings().size());
  const Positions X = mapRest(ours, [](const Eigen::Vector3d& p) {
    return Eigen::Vector3d(1.01 * p.x() + 0.1 * p.z(), p.y() + 0.2 * p.x(), p.z() + 0.15 * p.y());
  });
  const auto c2 = angularCos2(ours, X);
  ASSERT_LT(*std::max_element(c2.begin(), c2.end()), ours.zeta());
  const double e = energy(paper, X);
  ASSERT_GT(e, 0.0);
  EXPECT_NEAR(energy(ours, X), e, 1e-12 * e);
  const Eigen::MatrixXd Hp(hessian(paper, paper.rest())), Ho(hessian(ours, ours.rest()));
  // Not the same matrix (the springs couple other masses), but the same quadratic form on an
  // affine displacement field, which the energy above already checks to second order; at rest
  // both are semidefinite with the same six rigid-motion null directions.
  EXPECT_GE(smallestEigenvalue(Ho), -1e-9 * spectralNorm(Ho));
  EXPECT_GE(smallestEigenvalue(Hp), -1e-9 * spectralNorm(Hp));
}

// The smooth form of Eq. 11 is the paper's term less its tangent at ζ: zero value and slope at
// ζ, the paper's second derivative, and the paper's blow-up as c² → 1.
TEST(EnergyExtraBending, SmoothFormIsThePaperTermLessItsTangent) {
  const double zeta = 0.5;
  for (double s : {0.5 + 1e-9, 0.6, 0.9, 0.999}) {
    SCOPED_TRACE(testing::Message() << "c^2 " << s);
    double p1, p2, q1, q2;
    const double paper = detail::extraBendingProfile(s, zeta, false, &p1, &p2);
    const double smooth = detail::extraBendingProfile(s, zeta, true, &q1, &q2);
    EXPECT_NEAR(smooth, paper - (s - zeta) / (1.0 - zeta), 1e-12 * std::max(1.0, paper));
    EXPECT_NEAR(q1, p1 - 1.0 / (1.0 - zeta), 1e-12 * std::max(1.0, p1));
    EXPECT_DOUBLE_EQ(q2, p2);
  }
  double q1, q2;
  EXPECT_LT(detail::extraBendingProfile(zeta + 1e-9, zeta, true, &q1, &q2), 1e-17);
  EXPECT_LT(q1, 1e-8);
}

TEST(LatticeModel, NamesTheModelItsTermsMake) {
  LatticeSettings s;
  EXPECT_EQ(s.modelName(), "default");
  ASSERT_TRUE(s.setModel("paper").ok());
  EXPECT_EQ(s.modelName(), "paper");
  EXPECT_EQ(LatticeSettings::paper().modelName(), "paper");
  ASSERT_TRUE(s.setModel("default").ok());
  s.springs.extra_bending_factor = 2.0;
  EXPECT_EQ(s.modelName(), "custom");
  EXPECT_FALSE(s.setModel("springy").ok());
}

}  // namespace
}  // namespace defvol
