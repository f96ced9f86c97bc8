// `defvol bench fidelity`: how close each model's minimum energy comes to the solid's. A bar of
// the lattice's own hull (0.8 × 0.03 × 0.03 m, E = 1 MPa, ν = 0.3) is held by pipe constraints;
// the springs, the finite elements and beam theory are set beside CalculiX's C3D8I solution
// (stated figures, or rerun with --calculix), ratios printed (docs/model.md "Against CalculiX").

#include <fmt/core.h>

#include <cmath>
#include <nlohmann/json.hpp>
#include <optional>

#include "app/commands.h"
#include "app/pipe_options.h"
#include "body/initial_guess.h"
#include "core/external_program.h"
#include "core/units.h"
#include "experiments/calculix_reference.h"
#include "output/json_file.h"
#include "solve/shape_solver.h"

namespace defvol::app {

namespace {

// The reference bar: the hull of the 21×3×3 lattice at spacing 0.04 / 0.015 / 0.015.
constexpr double kLength = 0.8, kSide = 0.03, kYoung = 1e6, kPoisson = 0.3;

struct FidelityCase {
  std::string name;
  PipeConstraint constraint;
  double calculix;             ///< stated: CalculiX 2.20, C3D8I 80×4×4, NLGEOM, 40 increments [J]
  std::optional<double> beam;  ///< beam theory [J], where it has a closed form
};

std::vector<FidelityCase> fidelityCases() {
  const double L = kLength, pi = kPi;
  const double EA = kYoung * kSide * kSide, EI = kYoung * std::pow(kSide, 4) / 12.0;
  auto arc = [&](double angle) {  // an arc of length L turning by `angle` in the x–y plane
    return PipeConstraint{L * std::sin(angle) / angle, L * (1.0 - std::cos(angle)) / angle, 0.0,
                          angle, 0.0};
  };
  auto bending = [&](double angle) { return 0.5 * EI * std::pow(angle / L, 2) * L; };
  // The arc above in the plane through x tilted by `tilt` about x. Face B keeps the constraint's
  // roll-free orientation, which is not the arc's transported frame: some twist too.
  auto tilted = [&](double angle, double tilt) {
    const PipeConstraint a = arc(angle);
    const Eigen::Vector3d axis(std::cos(angle), std::sin(angle) * std::cos(tilt),
                               std::sin(angle) * std::sin(tilt));
    return PipeConstraint{a.x, a.y * std::cos(tilt), a.y * std::sin(tilt),
                          std::atan2(axis.y(), axis.x()), std::asin(axis.z())};
  };
  // Guided end offset δ with the ends held apart at L: the clamped-guided cubic, 6EIδ²/L³, plus
  // the stretch its extra arc length 0.6δ²/L costs, EA(0.6δ²/L)²/(2L).
  const double d = 0.05;
  const double offset =
      6.0 * EI * d * d / std::pow(L, 3) + 0.5 * EA * std::pow(0.6 * d * d / L, 2) / L;
  return {
      {"stretch 2%", {1.02 * L, 0, 0, 0, 0}, 0.14735, 0.5 * EA * 0.02 * 0.02 * L},
      {"offset 0.05 m", {L, d, 0, 0, 0}, 0.0039007, offset},
      {"bend 30 deg", arc(pi / 6), 0.011596, bending(pi / 6)},
      {"bend 90 deg", arc(pi / 2), 0.10429, bending(pi / 2)},
      {"arc 60 deg tilted 30", tilted(pi / 3, pi / 6), 0.048064, std::nullopt},
  };
}

struct FidelityOptions {
  std::string lattice = "21x3x3";
  std::string law = "stvk";
  std::string element = "quadratic";
  std::string springs = "springs";
  bool calculix = false;
  std::string ccx;
  std::string calculix_dir = "out/fidelity_calculix";
  std::string calculix_elements = "80x4x4";
  std::string json;
};

struct ModelEnergy {
  double energy = 0.0;
  bool converged = false;
  int iterations = 0;
  double ms = 0.0;
};

ModelEnergy minimumEnergy(const Lattice& lattice, const PipeConstraint& c) {
  const SolveResult r = minimize(lattice, c.fixedMasses(lattice), hermiteGuess(lattice, c));
  return {r.energy, r.converged(), r.iterations, 1e3 * r.seconds};
}

Result<Lattice> barLattice(const FidelityOptions& o, const std::string& model) {
  PipeOptions pipe;
  pipe.lattice = o.lattice;
  pipe.size = fmt::format("{},{},{}", kLength, kSide, kSide);
  pipe.youngs_modulus = kYoung;
  pipe.poisson_ratio = kPoisson;
  pipe.model = model;
  pipe.law = o.law;
  Result<LatticeSettings> s = pipe.latticeSettings();
  if (!s)
    return s.error();
  if (o.element == "trilinear")
    s.value().fem.element = FemElementKind::kTrilinear;
  else if (o.element != "quadratic")
    return Error{"--element: expected quadratic or trilinear, got '" + o.element + "'"};
  return Lattice::create(s.value());
}

std::string cell(const std::optional<double>& v, const char* format) {
  return v ? fmt::format(fmt::runtime(format), *v) : "-";
}

int runFidelity(const FidelityOptions& o) {
  Result<Lattice> springs = barLattice(o, o.springs);
  if (!springs)
    return badInput(springs.error().message);
  if (o.springs != "springs" && o.springs != "paper" && o.springs != "default")
    return badInput("--springs: expected springs or paper, got '" + o.springs + "'");
  Result<Lattice> fem = barLattice(o, "fem");
  if (!fem)
    return badInput(fem.error().message);
  CalculixBar bar;
  bar.size = {kLength, kSide, kSide};
  bar.young = kYoung;
  bar.poisson = kPoisson;
  std::string ccx;
  if (o.calculix) {
    Result<std::array<int, 3>> e = parseDims(o.calculix_elements, "--calculix-elements");
    if (!e)
      return badInput(e.error().message);
    bar.elements = e.value();
    ccx = o.ccx.empty() ? findOnPath("ccx") : o.ccx;
    if (ccx.empty())
      return badInput(
          "--calculix: ccx (CalculiX) is not on PATH; install the Debian package "
          "calculix-ccx or name the program with --ccx");
  }

  const FemMesh mesh = FemMesh::build(fem.value().settings().dims, fem.value().settings().spacing,
                                      fem.value().settings().fem.element);
  fmt::print(
      "bench fidelity: bar {:g} x {:g} x {:g} m (the lattice's hull), E {:g} Pa, nu {:g}; lattice "
      "{}; springs: {}; fem: {}, {} {} elements\n",
      kLength, kSide, kSide, kYoung, kPoisson, o.lattice, springs.value().settings().modelName(),
      o.law, mesh.elementCount(), o.element);
  fmt::print("reference: CalculiX C3D8I {}x{}x{}, NLGEOM, {} increments ({})\n", bar.elements[0],
             bar.elements[1], bar.elements[2], bar.increments,
             o.calculix ? "run now by " + ccx : "stated figures; --calculix reruns them");
  fmt::print("{:<22} {:>11} {:>11} {:>11} {:>11} | {:>8} {:>8} {:>8} | {:>6} {:>8}\n", "case",
             "springs J", "fem J", "beam J", "CalculiX J", "springs", "fem", "beam", "fem it",
             "fem ms");
  nlohmann::json cases = nlohmann::json::array();
  double worst = 0.0;
  for (const FidelityCase& c : fidelityCases()) {
    const ModelEnergy s = minimumEnergy(springs.value(), c.constraint);
    const ModelEnergy f = minimumEnergy(fem.value(), c.constraint);
    std::optional<double> ref;
    if (o.calculix) {
      const std::string name = fmt::format("case{}", cases.size());
      Result<double> e = runCalculix(ccx, o.calculix_dir, name, bar, c.constraint);
      if (!e)
        return badInput(e.error().message);
      ref = e.value();
    } else if (c.calculix > 0.0) {
      ref = c.calculix;
    }
    auto ratio = [&](const std::optional<double>& v) -> std::optional<double> {
      if (!v || !ref)
        return std::nullopt;
      return *v / *ref;
    };
    const std::optional<double> fem_ratio = ratio(f.energy);
    if (fem_ratio)
      worst = std::max(worst, std::abs(*fem_ratio - 1.0));
    const char* flag = s.converged && f.converged ? "" : "  (not converged)";
    fmt::print("{:<22} {:>11.5g} {:>11.5g} {:>11} {:>11} | {:>8} {:>8} {:>8} | {:>6} {:>8.2f}{}\n",
               c.name, s.energy, f.energy, cell(c.beam, "{:.5g}"), cell(ref, "{:.5g}"),
               cell(ratio(s.energy), "{:.3f}"), cell(fem_ratio, "{:.4f}"),
               cell(ratio(c.beam), "{:.3f}"), f.iterations, f.ms, flag);
    nlohmann::json j = {
        {"case", c.name},
        {"constraint",
         {c.constraint.x, c.constraint.y, c.constraint.z, c.constraint.theta * kDegreesPerRadian,
          c.constraint.phi * kDegreesPerRadian}},
        {"springs", s.energy},
        {"fem", f.energy},
        {"springs_converged", s.converged},
        {"fem_converged", f.converged},
        {"fem_iterations", f.iterations}};
    j["beam"] = c.beam ? nlohmann::json(*c.beam) : nlohmann::json(nullptr);
    j["calculix"] = ref ? nlohmann::json(*ref) : nlohmann::json(nullptr);
    j["fem_ratio"] = fem_ratio ? nlohmann::json(*fem_ratio) : nlohmann::json(nullptr);
    cases.push_back(j);
  }
  fmt::print("fem against CalculiX: largest |ratio - 1| {:.2f} %\n", 100.0 * worst);
  if (!o.json.empty()) {
    const nlohmann::json j = {{"lattice", o.lattice},
                              {"law", o.law},
                              {"element", o.element},
                              {"springs_model", springs.value().settings().modelName()},
                              {"calculix_rerun", o.calculix},
                              {"calculix_elements", bar.elements},
                              {"cases", cases},
                              {"fem_worst_relative_error", worst}};
    if (auto ok = writeJsonFile(o.json, j); !ok)
      return badInput(ok.error().message);
    fmt::print("wrote {}\n", o.json);
  }
  return 0;
}

}  // namespace

Runner addBenchFidelityCommand(CLI::App& bench) {
  auto opts = std::make_shared<FidelityOptions>();
  CLI::App* cmd = bench.add_subcommand(
      "fidelity",
      "Minimum energies of a bar held by pipe constraints with the springs, the finite elements "
      "and beam theory, against CalculiX (stated figures, or rerun with --calculix).");
  cmd->add_option("--lattice", opts->lattice, "masses along x, y, z of the bar's lattice")
      ->capture_default_str();
  cmd->add_option("--law", opts->law, "the finite elements' law: stvk (CalculiX's) or neo-hookean")
      ->capture_default_str();
  cmd->add_option("--element", opts->element,
                  "quadratic, or trilinear (the element that locks, for comparison)")
      ->capture_default_str();
  cmd->add_option("--springs", opts->springs, "the spring model beside them: springs or paper")
      ->capture_default_str();
  cmd->add_flag("--calculix", opts->calculix,
                "rerun the reference with CalculiX (ccx) from decks written for each case");
  cmd->add_option("--ccx", opts->ccx, "the CalculiX program (default: ccx on PATH)");
  cmd->add_option("--calculix-dir", opts->calculix_dir, "where the decks and outputs go")
      ->capture_default_str();
  cmd->add_option("--calculix-elements", opts->calculix_elements,
                  "the reference mesh, C3D8I elements along x, y, z")
      ->capture_default_str();
  cmd->add_option("--json", opts->json, "also write the table to this file");
  return [opts]() -> int { return runFidelity(*opts); };
}

}  // namespace defvol::app
