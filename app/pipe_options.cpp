#include "app/pipe_options.h"

#include <cmath>
#include <optional>
#include <sstream>

#include "app/option_checks.h"
#include "core/parse_number.h"
#include "core/units.h"

namespace defvol::app {

void PipeOptions::add(CLI::App& cmd) {
  cmd.add_option("--lattice", lattice, "masses along x (the pipe), y, z, as NXxNYxNZ")
      ->capture_default_str();
  cmd.add_option("--max-masses", max_masses,
                 "the most masses --lattice may have (the cap guards memory: 9 million took 6 GB "
                 "and failed)")
      ->capture_default_str()
      ->check(CLI::Range(8LL, 1'000'000'000LL));
  auto* size_option = cmd.add_option("--size", size, "overall rest size length,width,height [m]")
                          ->capture_default_str();
  auto* spacing_option =
      cmd.add_option("--spacing", spacing, "rest spring lengths lx,ly,lz [m] (instead of --size)");
  auto* e = cmd.add_option("-E,--youngs-modulus", youngs_modulus, "Young's modulus E [Pa]")
                ->capture_default_str()
                ->check(finiteNumber());
  auto* nu = cmd.add_option("--nu,--poisson-ratio", poisson_ratio, "Poisson's ratio, -1 < nu < 0.5")
                 ->capture_default_str()
                 ->check(finiteNumber());
  auto* l =
      cmd.add_option("--lambda", lambda, "first Lame constant [Pa] (with --mu, replaces E, nu)")
          ->check(finiteNumber());
  auto* m = cmd.add_option("--mu", mu, "shear modulus [Pa] (with --lambda)")->check(finiteNumber());
  l->needs(m);
  m->needs(l);
  l->excludes(e)->excludes(nu);
  m->excludes(e)->excludes(nu);
  size_option->excludes(spacing_option);
  cmd.add_option("--zeta", zeta,
                 "cos^2 threshold of the extra bending energy (Eq. 11), 0 <= zeta < 1")
      ->capture_default_str()
      ->check(finiteNumber());
  cmd.add_option("--model", model,
                 "springs; paper: the paper's angular springs and Eq. 11 as printed; or fem: "
                 "finite elements over the lattice's hull (README \"Model\")")
      ->capture_default_str();
  cmd.add_option("--law", law, "the finite elements' material law: neo-hookean or stvk")
      ->capture_default_str();
  cmd.add_option("--solver", solver, "newton or cg")->capture_default_str();
  cmd.add_option(
         "--psd-model", psd_model,
         "Newton's model where the exact Hessian is indefinite: gauss-newton or eigen-clamped")
      ->capture_default_str();
  cmd.add_option("--tolerance", tolerance,
                 "stop when the largest force on a free mass is below tolerance x force scale")
      ->capture_default_str()
      ->check(finiteNumber());
  cmd.add_option("--max-iterations", max_iterations, "iteration cap (0: newton 200, cg 50000)")
      ->capture_default_str();
  cmd.add_option("--strain-limit", strain_limit, "elastic limit on |l - l0| / l0")
      ->capture_default_str()
      ->check(finiteNumber());
  cmd.add_option("--curvature-limit", curvature_limit, "limit on |cos angle| / (la + lb) [1/m]")
      ->capture_default_str()
      ->check(finiteNumber());
  cmd.callback([this, l] { lame_given = l->count() > 0; });
}

Result<std::array<int, 3>> parseDims(const std::string& text, const std::string& what) {
  std::array<int, 3> out{};
  std::istringstream in(text);
  char x1 = 0, x2 = 0;
  if (!(in >> out[0] >> x1 >> out[1] >> x2 >> out[2]) || x1 != 'x' || x2 != 'x' ||
      in.peek() != EOF) {
    return Error{what + " must look like 21x3x3 (three integers joined by 'x'), got '" + text +
                 "'"};
  }
  return out;
}

Result<std::vector<double>> parseNumbers(const std::string& text, size_t n,
                                         const std::string& what) {
  std::vector<double> out;
  std::string item;
  std::istringstream in(text);
  while (std::getline(in, item, ',')) {
    const std::optional<double> v = parseNumber(item);
    if (!v)
      return Error{what + ": '" + item + "' is not a number"};
    out.push_back(*v);
  }
  if (out.size() != n) {
    return Error{what + " needs " + std::to_string(n) + " comma-separated numbers, got " +
                 std::to_string(out.size()) + " in '" + text + "'"};
  }
  for (double v : out) {
    if (!std::isfinite(v))
      return Error{what + " must be finite numbers, got '" + text + "'"};
  }
  return out;
}

Result<PipeConstraint> parseConstraintDegrees(const std::string& text) {
  auto v = parseNumbers(text, 5, "--constraint (x,y,z in metres, theta,phi in degrees)");
  if (!v)
    return v.error();
  const auto& n = v.value();
  const double rad = kDegree;
  return PipeConstraint{n[0], n[1], n[2], n[3] * rad, n[4] * rad};
}

Result<LatticeSettings> PipeOptions::latticeSettings() const {
  LatticeSettings s;
  s.max_masses = max_masses;
  auto dims = parseDims(lattice, "--lattice");
  if (!dims)
    return dims.error();
  s.dims = dims.value();
  for (int a = 0; a < 3; ++a) {
    if (s.dims[a] < 2) {
      return Error{"--lattice: every dimension must be at least 2, got '" + lattice + "'"};
    }
  }
  if (!spacing.empty()) {
    auto sp = parseNumbers(spacing, 3, "--spacing");
    if (!sp)
      return sp.error();
    s.spacing = {sp.value()[0], sp.value()[1], sp.value()[2]};
  } else {
    auto sz = parseNumbers(size, 3, "--size");
    if (!sz)
      return sz.error();
    for (double v : sz.value()) {
      if (v <= 0.0)
        return Error{"--size: lengths must be positive metres, got '" + size + "'"};
    }
    s.spacing =
        LatticeSettings::spacingForSize(s.dims, {sz.value()[0], sz.value()[1], sz.value()[2]});
  }
  auto material = lame_given ? materialFromLame(lambda, mu)
                             : materialFromYoungPoisson(youngs_modulus, poisson_ratio);
  if (!material)
    return material.error();
  s.material = material.value();
  s.springs.zeta = zeta;
  if (auto m = s.setModel(model); !m)
    return Error{"--model: " + m.error().message};
  const Result<FemLaw> parsed = femLawFromString(law);
  if (!parsed)
    return Error{"--law: " + parsed.error().message};
  s.fem.law = parsed.value();
  return s;
}

Result<Lattice> PipeOptions::buildLattice() const {
  auto settings = latticeSettings();
  if (!settings)
    return settings.error();
  return Lattice::create(settings.value());
}

Result<SolverSettings> PipeOptions::solverSettings() const {
  auto kind = solverKindFromString(solver);
  if (!kind)
    return Error{"--solver: " + kind.error().message};
  SolverSettings s;
  s.kind = kind.value();
  s.tolerance = tolerance;
  const Result<HessianModel> psd = psdModelFromString(psd_model);
  if (!psd)
    return Error{"--psd-model: " + psd.error().message};
  s.psd_model = psd.value();
  s.max_iterations = max_iterations;
  if (auto ok = s.validate(); !ok)
    return ok.error();
  return s;
}

Result<ShapeLimits> PipeOptions::limits() const {
  ShapeLimits l{strain_limit, curvature_limit};
  if (auto ok = l.validate(); !ok)
    return ok.error();
  return l;
}

}  // namespace defvol::app
