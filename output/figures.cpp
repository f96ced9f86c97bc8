#include "output/figures.h"

#include <fmt/core.h>

#include <algorithm>
#include <cmath>

#include "output/render_scene.h"
#include "render/lattice_surface.h"
#include "scenario/scenario_world.h"
#include "solve/shape_checks.h"
#include "solve/shape_solver.h"

namespace defvol {

FigureSpec pathSnapshots(const Scenario& sc, const Lattice& lattice, const DensePath& path,
                         const RenderOptions& o, ResampleStats* stats) {
  FigureSpec spec;
  spec.style = o.snapshot_style;
  spec.width = o.width;
  spec.height = o.height;
  spec.strain_range = o.strain_colours ? sc.problem.limits.strain : 0.0;
  const std::vector<Positions> states = resamplePath(lattice, path, o.snapshots, stats);
  const int n = static_cast<int>(states.size());
  for (int i = 0; i < n; ++i) {
    const double t = n > 1 ? double(i) / (n - 1) : 0.0;
    spec.states.push_back({states[size_t(i)], fmt::format("{}/{}  s = {:.2f}", i + 1, n, t)});
  }
  spec.caption =
      spec.style == RenderOptions::SnapshotStyle::kOverlay && n > 1
          ? fmt::format("{}: {} states at even spacing along the path, earlier ones fainter",
                        sc.name, n)
          : fmt::format("{}: {} states at even spacing along the path (s: fraction of its length)",
                        sc.name, n);
  return spec;
}

double strainRange(const Scenario& sc, double largest) {
  if (!(largest > 0.0) || largest > 0.5 * sc.problem.limits.strain)
    return sc.problem.limits.strain;
  const double p = std::pow(10.0, std::floor(std::log10(largest)));
  for (double m : {1.0, 2.0, 2.5, 5.0, 10.0}) {
    if (m * p >= largest)
      return m * p;
  }
  return sc.problem.limits.strain;
}

Result<FigureSpec> shapeFigure(const Scenario& sc, const Lattice& lattice, const RenderOptions& o,
                               bool before_after) {
  FigureSpec spec;
  spec.width = o.width;
  spec.height = o.height;
  spec.number_states = false;
  spec.style = RenderOptions::SnapshotStyle::kPanels;
  ShapeSolver solver(lattice, SolverSettings{});
  double largest = 0.0;
  const char* letters = "abcdefghijklmnopqrstuvwxyz";
  int panel = 0;
  for (const ShapeCase& shape : sc.shapes) {
    const Positions guess = initialShape(lattice, shape);
    const SolveResult r = solver.solve(shape.fixed, guess);
    if (!r.converged()) {
      return Error{sc.path + ": shape '" + shape.name + "' does not converge (" +
                   toString(r.status) + "); check it with defvol check"};
    }
    const auto add = [&](const Positions& X, const std::string& what) {
      const std::string prefix =
          sc.shapes.size() > 1 || before_after ? fmt::format("({}) ", letters[panel % 26]) : "";
      spec.states.push_back({X, prefix + what});
      // The colour range follows the bulk of the strain field, not its peak under a poke: the
      // 95th percentile of |strain| over the masses (the peak saturates).
      Eigen::VectorXd e = massStrain(lattice, X).cwiseAbs();
      std::sort(e.data(), e.data() + e.size());
      largest = std::max(largest, e[static_cast<Eigen::Index>(0.95 * double(e.size() - 1))]);
      ++panel;
    };
    if (before_after) {
      add(guess, fmt::format("{}: the initial guess, max strain {:.3f}", shape.name,
                             maxStrain(lattice, guess)));
    }
    add(r.positions, fmt::format("{}: minimum-energy shape, max strain {:.3f}, {:.3g} J",
                                 shape.name, maxStrain(lattice, r.positions), r.energy));
    const std::vector<render::SceneObstacle> marks = constraintMarks(lattice, shape);
    spec.marks.insert(spec.marks.end(), marks.begin(), marks.end());
  }
  if (spec.states.size() == 1) {
    spec.style = RenderOptions::SnapshotStyle::kOverlay;
    spec.caption = sc.name + ", " + spec.states.front().label;
  }
  spec.strain_range = strainRange(sc, largest);
  return spec;
}

}  // namespace defvol
