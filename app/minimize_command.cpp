// `defvol minimize`: one minimum-energy shape of a pipe under a five-parameter constraint.

#include <fmt/core.h>
#include <fmt/ranges.h>

#include <nlohmann/json.hpp>

#include "app/commands.h"
#include "app/pipe_options.h"
#include "body/elastic_model.h"
#include "core/units.h"
#include "output/json_file.h"
#include "output/minimize_json.h"
#include "solve/pipe_minimization.h"

namespace defvol::app {

namespace {

struct MinimizeOptions {
  PipeOptions pipe;
  // A 90° bend in the x–y plane: the default demonstration.
  std::string constraint = "0.65,0.6,0,90,0";
  std::string json;
};

int runMinimize(const MinimizeOptions& o) {
  auto lattice_result = o.pipe.buildLattice();
  if (!lattice_result)
    return badInput(lattice_result.error().message);
  const Lattice& lattice = lattice_result.value();
  auto solver_settings = o.pipe.solverSettings();
  if (!solver_settings)
    return badInput(solver_settings.error().message);
  auto limits = o.pipe.limits();
  if (!limits)
    return badInput(limits.error().message);
  auto constraint_result = parseConstraintDegrees(o.constraint);
  if (!constraint_result)
    return badInput(constraint_result.error().message);
  const PipeConstraint& c = constraint_result.value();
  if (auto ok = c.validate(lattice); !ok)
    return badInput("--constraint: " + ok.error().message);

  const PipeMinimization m = minimizePipe(lattice, c, solver_settings.value(), limits.value());
  const SolveResult& r = m.solve;
  const EquilibriumReport& check = m.check;

  const auto& s = lattice.settings();
  const auto& sp = lattice.spacing();
  const double deg = kDegreesPerRadian;
  fmt::print(
      "defvol minimize: {}x{}x{} lattice, spacing {:g} x {:g} x {:g} m, lambda {:.4g} Pa, mu "
      "{:.4g} Pa, zeta {:g}\n",
      s.dims[0], s.dims[1], s.dims[2], sp[0], sp[1], sp[2], s.material.lambda, s.material.mu,
      s.springs.zeta);
  fmt::print("model: {}\n", lattice.elastic().summary());
  fmt::print("constraint: B at ({:g}, {:g}, {:g}) m, theta {:g} deg, phi {:g} deg\n", c.x, c.y, c.z,
             c.theta * deg, c.phi * deg);
  fmt::print(
      "solver {}: {} after {} iterations{} in {:.2f} ms; energy {:.6g} J, max force {:.3g} N "
      "(tolerance {:.3g} N)\n",
      toString(solver_settings.value().kind), toString(r.status), r.iterations,
      r.saddle_escapes ? fmt::format(" and {} saddle escapes", r.saddle_escapes) : "",
      r.seconds * 1e3, r.energy, r.grad_norm,
      solver_settings.value().tolerance * lattice.forceScale());
  fmt::print(
      "shape: strain {:.4g} (limit {:g}), curvature {:.4g} 1/m (limit {:g}), inverted cells {}, "
      "self-intersecting {}, min eigenvalue {:.4g} N/m ({})\n",
      check.shape.strain_max, limits.value().strain, check.shape.curvature_max,
      limits.value().curvature, check.shape.inverted_cells,
      check.shape.self_intersecting ? "yes" : "no", check.min_eigenvalue,
      check.stable ? "stable" : "unstable");
  const Verdict& verdict = m.verdict;
  fmt::print("valid: {}\n", verdict.valid()
                                ? "yes"
                                : "no: " + fmt::format("{}", fmt::join(verdict.reasons, "; ")));

  if (!o.json.empty()) {
    const nlohmann::json j = minimizeJson(lattice, c, solver_settings.value(), m);
    if (auto ok = writeJsonFile(o.json, j); !ok)
      return badInput(ok.error().message);
    fmt::print("wrote {}\n", o.json);
  }
  return verdict.valid() ? 0 : 1;
}

}  // namespace

Runner addMinimizeCommand(CLI::App& parent) {
  auto opts = std::make_shared<MinimizeOptions>();
  CLI::App* cmd = parent.add_subcommand(
      "minimize",
      "Minimum-energy shape of a pipe whose end B is held at x,y,z,theta,phi relative to end A. "
      "Exit 0 when it converges to a valid shape, 1 when not, 2 for bad input.");
  opts->pipe.add(*cmd);
  cmd->add_option("--constraint", opts->constraint,
                  "face B: x,y,z [m] of its centre in face A's frame, theta,phi [deg] of its axis")
      ->capture_default_str();
  cmd->add_option("--json", opts->json, "write the result (positions and checks) to this file");
  return [cmd, opts]() -> int {
    (void)cmd;
    return runMinimize(*opts);
  };
}

}  // namespace defvol::app
