// Google Benchmark micro-benchmarks of the solver's kernels on the default 21×3×3 pipe, bent.
// Run: build/bin/defvol_microbench

#include <benchmark/benchmark.h>

#include <Eigen/SparseCholesky>
#include <cmath>

#include "body/energy.h"
#include "body/initial_guess.h"
#include "solve/reduced_hessian.h"
#include "solve/shape_checks.h"
#include "solve/shape_solver.h"
#include "solve/skyline_ldlt.h"

namespace defvol {
namespace {

struct Fixture {
  Lattice lattice;
  PipeConstraint constraint;
  FixedMasses fixed;
  Positions X;

  explicit Fixture(int nx = 21)
      : lattice(make(nx)),
        constraint{0.8 * lattice.length(), 0.3 * lattice.length(), 0.1 * lattice.length(),
                   50 * M_PI / 180, 10 * M_PI / 180},
        fixed(constraint.fixedMasses(lattice)),
        X(minimize(lattice, fixed, hermiteGuess(lattice, constraint)).positions) {}

  static Lattice make(int nx) {
    LatticeSettings s;
    s.dims = {nx, 3, 3};
    s.spacing = {0.05, 0.05, 0.05};
    s.material = materialFromYoungPoisson(2e6, 0.3).value();
    return Lattice::create(s).value();
  }
};

const Fixture& fixture() {
  static const Fixture f;
  return f;
}

void BM_Energy(benchmark::State& state) {
  const Fixture& f = fixture();
  for (auto _ : state)
    benchmark::DoNotOptimize(energy(f.lattice, f.X));
}
BENCHMARK(BM_Energy);

void BM_EnergyAndGradient(benchmark::State& state) {
  const Fixture& f = fixture();
  Positions G;
  for (auto _ : state) {
    benchmark::DoNotOptimize(energyAndGradient(f.lattice, f.X, G));
    benchmark::ClobberMemory();
  }
}
BENCHMARK(BM_EnergyAndGradient);

void BM_HessianAssembly(benchmark::State& state) {
  const Fixture& f = fixture();
  const ReducedHessian reduced(f.lattice, f.fixed.mask(f.lattice.massCount()));
  Eigen::SparseMatrix<double> H = reduced.pattern();
  const auto model = static_cast<HessianModel>(state.range(0));
  for (auto _ : state) {
    reduced.assemble(f.X, model, H);
    benchmark::ClobberMemory();
  }
  state.SetLabel(toString(model));
}
BENCHMARK(BM_HessianAssembly)
    ->Arg(static_cast<int>(HessianModel::kExact))
    ->Arg(static_cast<int>(HessianModel::kEigenClamped))
    ->Arg(static_cast<int>(HessianModel::kGaussNewton));

void BM_Factorization(benchmark::State& state) {
  const Fixture& f = fixture();
  const ReducedHessian reduced(f.lattice, f.fixed.mask(f.lattice.massCount()));
  Eigen::SparseMatrix<double> H = reduced.pattern();
  reduced.assemble(f.X, HessianModel::kExact, H);
  Eigen::SimplicialLDLT<Eigen::SparseMatrix<double>, Eigen::Lower, Eigen::NaturalOrdering<int>>
      ldlt;
  ldlt.analyzePattern(H);
  for (auto _ : state) {
    ldlt.factorize(H);
    benchmark::ClobberMemory();
  }
}
BENCHMARK(BM_Factorization);

void BM_SkylineFactorization(benchmark::State& state) {
  const Fixture& f = fixture();
  const ReducedHessian reduced(f.lattice, f.fixed.mask(f.lattice.massCount()));
  Eigen::SparseMatrix<double> H = reduced.pattern();
  reduced.assemble(f.X, HessianModel::kExact, H);
  SkylineLdlt ldlt;
  ldlt.analyzePattern(H);
  for (auto _ : state) {
    benchmark::DoNotOptimize(ldlt.factorize(H));
    benchmark::ClobberMemory();
  }
  state.SetLabel("envelope " + std::to_string(ldlt.envelopeSize()));
}
BENCHMARK(BM_SkylineFactorization);

void BM_ShapeChecks(benchmark::State& state) {
  const Fixture& f = fixture();
  for (auto _ : state)
    benchmark::DoNotOptimize(checkShape(f.lattice, f.X));
}
BENCHMARK(BM_ShapeChecks);

void BM_NewtonSolveFromHermite(benchmark::State& state) {
  const Fixture& f = fixture();
  ShapeSolver solver(f.lattice, SolverSettings{});
  const Positions guess = hermiteGuess(f.lattice, f.constraint);
  for (auto _ : state)
    benchmark::DoNotOptimize(solver.solve(f.fixed, guess).energy);
}
BENCHMARK(BM_NewtonSolveFromHermite)->Unit(benchmark::kMillisecond);

// One continuation step of the local planner: from an equilibrium, face B moved by 5 mm and
// turned by 0.5°, warm-started from the previous shape.
void BM_ContinuationStep(benchmark::State& state) {
  const Fixture& f = fixture();
  ShapeSolver solver(f.lattice, SolverSettings{});
  PipeConstraint next = f.constraint;
  next.x -= 0.005;
  next.theta += 0.5 * M_PI / 180;
  const FixedMasses fixed = next.fixedMasses(f.lattice);
  SolveResult r;
  for (auto _ : state) {
    r = solver.solve(fixed, f.X);
    benchmark::DoNotOptimize(r.energy);
  }
  state.counters["iterations"] = r.iterations;
  state.counters["evaluations"] = r.evaluations;
}
BENCHMARK(BM_ContinuationStep)->Unit(benchmark::kMicrosecond);

}  // namespace
}  // namespace defvol

BENCHMARK_MAIN();
