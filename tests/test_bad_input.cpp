// Bad input is an error value, not a crash or a silently wrong model (result.h): each validating
// entry point rejects what the model cannot represent, and says which quantity was wrong so that
// the person who wrote the scenario can fix it. Valid input next to each boundary is accepted.

#include <gtest/gtest.h>

#include <array>
#include <cctype>
#include <cmath>
#include <functional>
#include <limits>
#include <string>
#include <vector>

#include "body/fixed_masses.h"
#include "body/lattice.h"
#include "body/material.h"
#include "body/pipe_constraint.h"
#include "planning/configuration.h"

namespace defvol {
namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
constexpr double kInf = std::numeric_limits<double>::infinity();

bool isWordChar(char c) {
  return std::isalnum(static_cast<unsigned char>(c)) || c == '_';
}

// True when `word` occurs in `text` not glued to other letters or digits: "x" must be the axis
// or the parameter, not the x in "fixed"; "3" the index, not a digit of 0.3.
bool hasWord(const std::string& text, const std::string& word) {
  for (size_t at = text.find(word); at != std::string::npos; at = text.find(word, at + 1)) {
    const bool starts = at == 0 || !isWordChar(text[at - 1]) || !isWordChar(word.front());
    const size_t end = at + word.size();
    const bool ends = end == text.size() || !isWordChar(text[end]) || !isWordChar(word.back());
    if (starts && ends)
      return true;
  }
  return false;
}

bool contains(const std::string& text, const std::string& part) {
  return text.find(part) != std::string::npos;
}

// The error's message, or a marker that fails every check below when the input was accepted.
template <typename T>
std::string messageOf(const Result<T>& r) {
  return r.ok() ? std::string("<accepted>") : r.error().message;
}

Material validMaterial() {
  return materialFromYoungPoisson(1e6, 0.3).value();
}

LatticeSettings validSettings() {
  LatticeSettings s;
  s.dims = {5, 4, 3};
  s.spacing = {0.1, 0.2, 0.3};
  s.material = validMaterial();
  s.springs.zeta = 0.5;
  return s;
}

Lattice validLattice() {
  return Lattice::create(validSettings()).value();
}

const char* const kAxis[3] = {"x", "y", "z"};

// ---------------------------------------------------------------------------------------------
// Material.

// A library caller's planner settings are checked as the readers check them: the defaults pass,
// each number outside its range is refused by name.
TEST(BadInputPlannerSettings, ValidateNamesTheSettingOutsideItsRange) {
  EXPECT_TRUE(PlannerSettings{}.validate());
  const double nan = std::numeric_limits<double>::quiet_NaN();
  const std::vector<std::pair<std::string, std::function<void(PlannerSettings&)>>> cases = {
      {"resolution", [](PlannerSettings& p) { p.resolution = 0.0; }},
      {"resolution", [nan](PlannerSettings& p) { p.resolution = nan; }},
      {"time_limit", [](PlannerSettings& p) { p.time_limit = -1.0; }},
      {"neighbours", [](PlannerSettings& p) { p.neighbours = 0; }},
      {"end_shape_fraction", [](PlannerSettings& p) { p.end_shape_fraction = 0.6; }},
      {"threads", [](PlannerSettings& p) { p.threads = 0; }},
      {"seed", [](PlannerSettings& p) { p.seed = 0; }},
  };
  for (const auto& [key, spoil] : cases) {
    PlannerSettings p;
    spoil(p);
    const Status ok = p.validate();
    ASSERT_FALSE(ok) << key;
    EXPECT_NE(ok.error().message.find(key), std::string::npos) << ok.error().message;
  }
}

TEST(BadInputMaterial, YoungPoissonRejectsPoissonRatioOutsideTheOpenInterval) {
  // 0.5 is incompressible (λ infinite), beyond it and at −1 the material is unstable (negative
  // bulk or shear modulus); NaN and ∞ are not ratios at all.
  for (double nu : {0.5, 0.7, -1.0, -1.5, kNaN, kInf, -kInf}) {
    SCOPED_TRACE(testing::Message() << "nu = " << nu);
    const auto r = materialFromYoungPoisson(1e6, nu);
    EXPECT_FALSE(r.ok());
    const std::string msg = messageOf(r);
    EXPECT_TRUE(contains(msg, "Poisson") && hasWord(msg, "nu")) << msg;
  }
}

TEST(BadInputMaterial, YoungPoissonRejectsNonPositiveOrNonFiniteYoungsModulus) {
  for (double e : {0.0, -1.0, -1e6, kNaN, kInf, -kInf}) {
    SCOPED_TRACE(testing::Message() << "E = " << e);
    const auto r = materialFromYoungPoisson(e, 0.3);
    EXPECT_FALSE(r.ok());
    const std::string msg = messageOf(r);
    EXPECT_TRUE(contains(msg, "Young") && hasWord(msg, "E")) << msg;
  }
}

TEST(BadInputMaterial, YoungPoissonAcceptsValidInputAndConverts) {
  // E = 1 MPa, ν = 0.25: λ = Eν/((1+ν)(1−2ν)) = 0.25/(1.25·0.5) MPa = 0.4 MPa, and
  // μ = E/(2(1+ν)) = 0.4 MPa; both exact to a few ulps.
  const auto r = materialFromYoungPoisson(1e6, 0.25);
  ASSERT_TRUE(r.ok()) << messageOf(r);
  EXPECT_DOUBLE_EQ(r.value().lambda, 4e5);
  EXPECT_DOUBLE_EQ(r.value().mu, 4e5);
  // Just inside both ends of the interval, and ν = 0 (λ = 0) and auxetic ν < 0 (λ < 0): all
  // valid, and the resulting Lamé pair passes materialFromLame's check too (the bulk modulus
  // E/(3(1−2ν)) stays positive), so a lattice can be built from any accepted E, ν.
  for (double nu : {-0.999, -0.5, 0.0, 0.3, 0.49, 0.4999}) {
    SCOPED_TRACE(testing::Message() << "nu = " << nu);
    const auto m = materialFromYoungPoisson(1e6, nu);
    ASSERT_TRUE(m.ok()) << messageOf(m);
    EXPECT_TRUE(materialFromLame(m.value().lambda, m.value().mu).ok());
  }
  EXPECT_TRUE(materialFromYoungPoisson(1e-3, 0.3).ok());  // very soft is still a material
}

TEST(BadInputMaterial, LameRejectsNonPositiveShearModulus) {
  for (double mu : {0.0, -1.0, -1e6}) {
    SCOPED_TRACE(testing::Message() << "mu = " << mu);
    const auto r = materialFromLame(1e5, mu);
    EXPECT_FALSE(r.ok());
    const std::string msg = messageOf(r);
    EXPECT_TRUE(hasWord(msg, "mu")) << msg;
  }
}

TEST(BadInputMaterial, LameRejectsNonPositiveBulkModulus) {
  // Bulk modulus λ + 2μ/3: negative, and exactly zero (λ = −1, μ = 1.5 is exact in binary).
  for (auto [lambda, mu] : {std::array<double, 2>{-1.0, 1.0}, std::array<double, 2>{-1e6, 1e5},
                            std::array<double, 2>{-1.0, 1.5}}) {
    SCOPED_TRACE(testing::Message() << "lambda = " << lambda << ", mu = " << mu);
    const auto r = materialFromLame(lambda, mu);
    EXPECT_FALSE(r.ok());
    const std::string msg = messageOf(r);
    EXPECT_TRUE(contains(msg, "bulk") && hasWord(msg, "lambda")) << msg;
  }
}

TEST(BadInputMaterial, LameRejectsNonFiniteConstants) {
  for (double bad : {kInf, -kInf, kNaN}) {
    SCOPED_TRACE(testing::Message() << "value " << bad);
    const auto r1 = materialFromLame(bad, 1e5);
    EXPECT_FALSE(r1.ok());
    EXPECT_TRUE(hasWord(messageOf(r1), "lambda")) << messageOf(r1);
    const auto r2 = materialFromLame(1e5, bad);
    EXPECT_FALSE(r2.ok());
    EXPECT_TRUE(hasWord(messageOf(r2), "mu")) << messageOf(r2);
  }
}

TEST(BadInputMaterial, LameAcceptsValidConstants) {
  EXPECT_TRUE(materialFromLame(5.77e5, 3.85e5).ok());
  EXPECT_TRUE(materialFromLame(0.0, 1.0).ok());   // ν = 0
  EXPECT_TRUE(materialFromLame(-0.5, 1.0).ok());  // auxetic: bulk modulus 1/6 > 0
  const auto r = materialFromLame(2.0, 3.0);
  ASSERT_TRUE(r.ok());
  EXPECT_EQ(r.value().lambda, 2.0);
  EXPECT_EQ(r.value().mu, 3.0);
}

// ---------------------------------------------------------------------------------------------
// Lattice.

TEST(BadInputLattice, RejectsDimensionBelowTwo) {
  for (int axis = 0; axis < 3; ++axis)
    for (int n : {1, 0, -3}) {
      SCOPED_TRACE(testing::Message() << "axis " << kAxis[axis] << " dimension " << n);
      LatticeSettings s = validSettings();
      s.dims[axis] = n;
      const auto r = Lattice::create(s);
      EXPECT_FALSE(r.ok());
      const std::string msg = messageOf(r);
      EXPECT_TRUE(contains(msg, "dimension") && hasWord(msg, kAxis[axis])) << msg;
    }
}

TEST(BadInputLattice, RejectsNonPositiveOrNonFiniteSpacing) {
  for (int axis = 0; axis < 3; ++axis)
    for (double l : {-0.1, 0.0, -0.0, kNaN, kInf}) {
      SCOPED_TRACE(testing::Message() << "axis " << kAxis[axis] << " spacing " << l);
      LatticeSettings s = validSettings();
      s.spacing[axis] = l;
      const auto r = Lattice::create(s);
      EXPECT_FALSE(r.ok());
      const std::string msg = messageOf(r);
      EXPECT_TRUE(contains(msg, "spacing") && hasWord(msg, kAxis[axis])) << msg;
    }
}

TEST(BadInputLattice, RejectsZetaOutsideHalfOpenUnitInterval) {
  // ζ = 1 would switch Eq. 11 off entirely (c² < 1 always); above 1 the same, below 0 it would
  // subtract energy; NaN compares false with everything.
  for (double zeta : {-0.1, -1e-300, 1.0, 1.5, kNaN, kInf}) {
    SCOPED_TRACE(testing::Message() << "zeta " << zeta);
    LatticeSettings s = validSettings();
    s.springs.zeta = zeta;
    const auto r = Lattice::create(s);
    EXPECT_FALSE(r.ok());
    EXPECT_TRUE(hasWord(messageOf(r), "zeta")) << messageOf(r);
  }
}

TEST(BadInputLattice, RejectsInvalidMaterial) {
  // LatticeSettings' default material is all zero: a lattice made without choosing a material
  // must not silently have no stiffness.
  LatticeSettings s = validSettings();
  s.material = Material{};
  const auto r = Lattice::create(s);
  EXPECT_FALSE(r.ok());
  EXPECT_TRUE(hasWord(messageOf(r), "mu")) << messageOf(r);
}

// A material whose springs overflow or underflow a double is refused before anything is
// computed, with the range that works and the factor to get there (E = 1e200 Pa threw from the
// eigensolver and aborted; a denormal E never converged).
TEST(BadInputLattice, RejectsAStiffnessBeyondDoublePrecisionAndSaysByHowMuch) {
  for (const double scale : {1e300, 1e200, 1e-310, 1e-200}) {
    SCOPED_TRACE(testing::Message() << "material times " << scale);
    LatticeSettings s = validSettings();
    s.material.lambda *= scale;
    s.material.mu *= scale;
    const auto r = Lattice::create(s);
    ASSERT_FALSE(r.ok());
    const std::string msg = messageOf(r);
    EXPECT_TRUE(contains(msg, scale > 1 ? "too stiff" : "too soft")) << msg;
    EXPECT_TRUE(contains(msg, scale > 1 ? "divide" : "multiply")) << msg;
    EXPECT_TRUE(contains(msg, "1e-100 to 1e+100 N/m")) << msg;
  }
  for (const double l : {1e-9, 1e6}) {
    LatticeSettings s = validSettings();
    s.spacing[1] = l;
    const auto r = Lattice::create(s);
    ASSERT_FALSE(r.ok()) << l;
    EXPECT_TRUE(contains(messageOf(r), "outside 1e-06 to 10000 m")) << messageOf(r);
  }
}

TEST(BadInputLattice, AcceptsValidSettings) {
  EXPECT_TRUE(Lattice::create(validSettings()).ok());
  LatticeSettings s = validSettings();
  s.dims = {2, 2, 2};  // the smallest lattice: one cell
  EXPECT_TRUE(Lattice::create(s).ok());
  for (double zeta : {0.0, 0.999}) {  // both ends of [0, 1)
    s.springs.zeta = zeta;
    EXPECT_TRUE(Lattice::create(s).ok()) << "zeta " << zeta;
  }
  s.spacing = {1e-4, 1e3, 1.0};  // any positive lengths, however uneven
  EXPECT_TRUE(Lattice::create(s).ok());
}

// ---------------------------------------------------------------------------------------------
// Pipe constraint.

TEST(BadInputPipeConstraint, RejectsNonFiniteParameters) {
  const Lattice lattice = validLattice();
  const char* const names[5] = {"x", "y", "z", "theta", "phi"};
  for (int field = 0; field < 5; ++field)
    for (double bad : {kNaN, kInf, -kInf}) {
      SCOPED_TRACE(testing::Message() << names[field] << " = " << bad);
      PipeConstraint c = PipeConstraint::rest(lattice);
      double* values[5] = {&c.x, &c.y, &c.z, &c.theta, &c.phi};
      *values[field] = bad;
      const auto r = c.validate(lattice);
      EXPECT_FALSE(r.ok());
      EXPECT_TRUE(hasWord(messageOf(r), names[field])) << messageOf(r);
    }
}

TEST(BadInputPipeConstraint, RejectsFaceBCentredOnFaceA) {
  const Lattice lattice = validLattice();
  // Exactly on A, and a hair away (1e-6 of the length); orientation does not matter.
  const double tiny = 1e-6 * lattice.length();
  for (const PipeConstraint& c : {PipeConstraint{0, 0, 0, 0, 0}, PipeConstraint{0, 0, 0, 1.0, 0.5},
                                  PipeConstraint{tiny, -tiny, tiny, 3.0, -1.0}}) {
    SCOPED_TRACE(testing::Message() << "B at (" << c.x << ", " << c.y << ", " << c.z << ")");
    const auto r = c.validate(lattice);
    EXPECT_FALSE(r.ok());
    const std::string msg = messageOf(r);
    EXPECT_TRUE(hasWord(msg, "B") && hasWord(msg, "A")) << msg;
  }
}

TEST(BadInputPipeConstraint, AcceptsValidConstraints) {
  const Lattice lattice = validLattice();
  const double len = lattice.length();
  for (const PipeConstraint& c :
       {PipeConstraint::rest(lattice), PipeConstraint{0.5 * len, 0.3 * len, -0.2 * len, 1.0, 0.4},
        PipeConstraint{-0.5 * len, 0, 0, std::acos(-1.0), 0},  // folded back on itself: B behind A
        PipeConstraint{0.05 * len, 0, 0, 0, 0}}) {  // much shorter than the pipe, but off A
    const auto r = c.validate(lattice);
    EXPECT_TRUE(r.ok()) << messageOf(r);
  }
}

// ---------------------------------------------------------------------------------------------
// Fixed masses.

FixedMasses fixedAtRest(const Lattice& lattice, const std::vector<int>& indices) {
  FixedMasses f;
  f.indices = indices;
  f.targets.resize(static_cast<int>(indices.size()), 3);
  for (size_t r = 0; r < indices.size(); ++r) {
    const int m = indices[r];
    // Rest row for in-range indices; the origin otherwise (the index check must fire first).
    if (m >= 0 && m < lattice.massCount()) {
      f.targets.row(static_cast<int>(r)) = lattice.rest().row(m);
    } else {
      f.targets.row(static_cast<int>(r)).setZero();
    }
  }
  return f;
}

TEST(BadInputFixedMasses, RejectsIndexOutOfRange) {
  const Lattice lattice = validLattice();
  const int n = lattice.massCount();
  for (int bad : {-1, n, n + 100}) {
    SCOPED_TRACE(testing::Message() << "index " << bad);
    const auto r = fixedAtRest(lattice, {0, bad, 2}).validate(lattice);
    EXPECT_FALSE(r.ok());
    EXPECT_TRUE(hasWord(messageOf(r), std::to_string(bad))) << messageOf(r);
  }
}

TEST(BadInputFixedMasses, RejectsDuplicateIndex) {
  const Lattice lattice = validLattice();
  const auto r = fixedAtRest(lattice, {3, 7, 11, 7}).validate(lattice);
  EXPECT_FALSE(r.ok());
  EXPECT_TRUE(hasWord(messageOf(r), "7")) << messageOf(r);
}

TEST(BadInputFixedMasses, RejectsNonFiniteTarget) {
  const Lattice lattice = validLattice();
  for (int axis = 0; axis < 3; ++axis)
    for (double bad : {kNaN, kInf, -kInf}) {
      SCOPED_TRACE(testing::Message() << "target axis " << axis << " = " << bad);
      FixedMasses f = fixedAtRest(lattice, {4, 5, 6});
      f.targets(1, axis) = bad;
      const auto r = f.validate(lattice);
      EXPECT_FALSE(r.ok());
      const std::string msg = messageOf(r);
      EXPECT_TRUE(contains(msg, "target") && hasWord(msg, "5")) << msg;
    }
}

TEST(BadInputFixedMasses, RejectsEmptySetAndMissingTargets) {
  const Lattice lattice = validLattice();
  EXPECT_FALSE(FixedMasses{}.validate(lattice).ok());
  FixedMasses f = fixedAtRest(lattice, {1, 2, 3});
  f.targets.conservativeResize(2, 3);
  const auto r = f.validate(lattice);
  EXPECT_FALSE(r.ok());
  EXPECT_TRUE(contains(messageOf(r), "target")) << messageOf(r);
}

TEST(BadInputFixedMasses, AcceptsValidSets) {
  const Lattice lattice = validLattice();
  EXPECT_TRUE(fixedAtRest(lattice, {0}).validate(lattice).ok());
  EXPECT_TRUE(fixedAtRest(lattice, {lattice.massCount() - 1, 0, 17}).validate(lattice).ok());
  const FixedMasses pipe = PipeConstraint::rest(lattice).fixedMasses(lattice);
  const auto r = pipe.validate(lattice);
  EXPECT_TRUE(r.ok()) << messageOf(r);
}

}  // namespace
}  // namespace defvol
