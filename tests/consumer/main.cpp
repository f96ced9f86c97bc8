// A program outside defvol's tree, built against an installed defvol (find_package(defvol)): it
// minimizes shapes through the public headers and checks them against closed-form answers, the
// installed `defvol minimize` (when given its energy), and draws one with the installed renderer.
//
//   defvol_consumer [CLI_ENERGY]
//     CLI_ENERGY  the "energy" of `defvol minimize --lattice 21x3x3 --size 1,0.1,0.1 -E 2e6
//                 --nu 0.3 --constraint 0.65,0.6,0,90,0 --json F`
// Prints one line per check; exit 0 when all pass, 1 when one fails, 2 for a bad argument.
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <string>

#include "body/energy.h"
#include "body/initial_guess.h"
#include "body/lattice.h"
#include "body/material.h"
#include "body/pipe_constraint.h"
#include "core/units.h"
#include "planning/configuration.h"
#include "render/camera.h"
#include "render/scene_renderer.h"
#include "solve/shape_solver.h"

namespace {

using namespace defvol;

int failures = 0;

void report(bool pass, const std::string& what) {
  std::printf("%s %s\n", pass ? "ok  " : "FAIL", what.c_str());
  if (!pass)
    ++failures;
}

std::string num(double v) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.10g", v);
  return buf;
}

Lattice makeLattice(std::array<int, 3> dims, std::array<double, 3> size) {
  LatticeSettings s;
  s.dims = dims;
  s.spacing = LatticeSettings::spacingForSize(dims, size);
  s.material = materialFromYoungPoisson(2e6, 0.3).value();
  Result<Lattice> lattice = Lattice::create(s);
  if (!lattice) {
    std::fprintf(stderr, "defvol_consumer: %s\n", lattice.error().message.c_str());
    std::exit(1);
  }
  return std::move(lattice).value();
}

// The straight pipe stretched by delta along its axis stays a uniform stretch (every angle stays
// right, so the angular springs are at rest): its (nx−1)·ny·nz axial springs, each
// k = (ly lz / lx)(μ + λ/2), share the stretch, E = ny nz k delta² / (nx − 1).
void checkStretchedPipe() {
  const Lattice lattice = makeLattice({11, 3, 3}, {0.5, 0.1, 0.1});
  // Zero but for the round-off in the rest positions (i lx, (j − 1) ly): the bound, about the
  // energy of one spring strained by 1e-10, is far above that round-off (strains of 1e-16) and
  // far below any deformation.
  const double rest_energy = energy(lattice, lattice.rest());
  const double rest_bound = 1e-20 * lattice.forceScale() * lattice.spacing()[0];
  report(rest_energy >= 0.0 && rest_energy <= rest_bound,
         "the pipe at rest: energy " + num(rest_energy) + " J, zero to round-off (" +
             num(rest_bound) + " J)");

  const double delta = 0.01 * lattice.length();
  PipeConstraint c = PipeConstraint::rest(lattice);
  c.x += delta;
  SolverSettings settings;
  settings.tolerance = 1e-10;
  const SolveResult r = minimize(lattice, c.fixedMasses(lattice), lattice.rest(), settings);
  report(r.converged(), std::string("stretched pipe: ") + toString(r.status) + " after " +
                            std::to_string(r.iterations) + " iterations");
  report(r.grad_norm <= settings.tolerance * lattice.forceScale(),
         "stretched pipe: max force " + num(r.grad_norm) + " N within the tolerance");

  const auto& sp = lattice.spacing();
  const Material& m = lattice.settings().material;
  const double k = sp[1] * sp[2] / sp[0] * (m.mu + 0.5 * m.lambda);
  const double expected = lattice.ny() * lattice.nz() * k * delta * delta / (lattice.nx() - 1);
  // Newton's error in the positions is at the force tolerance (1e-10 of the force scale); the
  // energy's error is of its square: 1e-9 relative leaves room for round-off only.
  report(std::abs(r.energy - expected) <= 1e-9 * expected,
         "stretched pipe: energy " + num(r.energy) + " J, closed form " + num(expected) + " J");
}

// The README's bent pipe, minimized as `defvol minimize` does (the Hermite guess, the default
// Newton solver): the same library code on the same input gives the same double, and the JSON
// prints doubles exactly, so the two may differ by round-off of nothing.
SolveResult bentPipe(const Lattice& lattice) {
  const PipeConstraint c{0.65, 0.6, 0.0, 90.0 * kDegree, 0.0};
  return minimize(lattice, c.fixedMasses(lattice), hermiteGuess(lattice, c));
}

void checkAgainstCli(const SolveResult& r, double cli_energy) {
  report(r.converged(), std::string("bent pipe: ") + toString(r.status));
  report(std::abs(r.energy - cli_energy) <= 1e-12 * std::abs(cli_energy),
         "bent pipe: energy " + num(r.energy) + " J, defvol minimize " + num(cli_energy) + " J");
}

// The renderer draws the bent shape: the pixel under the lattice's middle mass is its orange,
// not the grey-blue background.
void checkRender(const Lattice& lattice, const Positions& X) {
  auto renderer = render::SceneRenderer::create({1, false, 256});
  if (!renderer) {
    report(false, "renderer: " + renderer.error().message);
    return;
  }
  renderer.value()->setBody({{lattice.nx(), lattice.ny(), lattice.nz()}, lattice.rest()});
  render::View view;
  view.width = 160;
  view.height = 120;
  view.bounds =
      Eigen::AlignedBox3d(X.colwise().minCoeff().transpose(), X.colwise().maxCoeff().transpose());
  view.camera = render::frameBox(view.bounds, 160.0 / 120.0, 0.0, 1.2, 0.7);
  view.ground = false;
  render::LatticeDrawing drawn;
  drawn.X = X;
  const render::Image image = renderer.value()->render(view, {drawn});
  Eigen::Vector2d px;
  const int middle = lattice.index(lattice.nx() / 2, lattice.ny() / 2, lattice.nz() - 1);
  const bool seen = !image.empty() &&
                    render::Projection(view.camera, 160, 120, view.bounds)
                        .toPixel(X.row(middle).transpose(), &px) &&
                    px.x() >= 0 && px.x() < 160 && px.y() >= 0 && px.y() < 120;
  const render::Rgba c = seen ? image.at(int(px.x()), int(px.y())) : render::Rgba{};
  report(seen && c.r > c.b + 60, "renderer: pixel under the middle mass (" + std::to_string(c.r) +
                                     "," + std::to_string(c.g) + "," + std::to_string(c.b) +
                                     ") is the lattice's orange");
}

// Planning's configurations interpolate linearly in the constraint.
void checkPlanningInterpolation(const Lattice& lattice) {
  Configuration a{PipeConstraint::rest(lattice)};
  Configuration b = a;
  b.constraint.y = 0.2;
  const Configuration mid = interpolate(a, b, 0.5);
  report(std::abs(mid.constraint.y - 0.1) < 1e-15, "planning: halfway configuration y = 0.1");
}

}  // namespace

int main(int argc, char** argv) {
  if (argc > 2) {
    std::fprintf(stderr, "usage: defvol_consumer [CLI_ENERGY]\n");
    return 2;
  }
  checkStretchedPipe();
  const Lattice lattice = makeLattice({21, 3, 3}, {1.0, 0.1, 0.1});
  const SolveResult bent = bentPipe(lattice);
  if (argc == 2) {
    char* end = nullptr;
    const double cli_energy = std::strtod(argv[1], &end);
    if (end == argv[1] || *end != '\0' || !std::isfinite(cli_energy)) {
      std::fprintf(stderr, "defvol_consumer: CLI_ENERGY '%s' is not a finite number\n", argv[1]);
      return 2;
    }
    checkAgainstCli(bent, cli_energy);
  }
  checkRender(lattice, bent.positions);
  checkPlanningInterpolation(lattice);
  std::printf("%s\n", failures == 0 ? "all checks passed" : "some checks FAILED");
  return failures == 0 ? 0 : 1;
}
