// `defvol bench minimize`: the paper's experiment (§4.2, 100 random deformations of the pipe),
// both solvers on the same constraints in the same run, and a scaling series in pipe length.

#include <fmt/core.h>

#include <algorithm>
#include <cmath>
#include <nlohmann/json.hpp>
#include <numeric>
#include <optional>
#include <random>

#include "app/commands.h"
#include "app/pipe_options.h"
#include "body/elastic_model.h"
#include "body/initial_guess.h"
#include "core/quantile.h"
#include "core/units.h"
#include "output/json_file.h"

namespace defvol::app {

namespace {

struct BenchOptions {
  PipeOptions pipe;
  int cases = 100;
  unsigned long long seed = 1;
  std::string sizes = "21,41,81,161";
  int scaling_cases = 20;
  int repeats = 3;
  std::string scaling_solvers = "newton,cg";
  bool no_scaling = false;
  std::string json;
};

struct Stats {
  double mean = 0, median = 0, stddev = 0, p95 = 0;
};

Stats stats(std::vector<double> v) {
  Stats s;
  if (v.empty())
    return s;
  std::sort(v.begin(), v.end());
  const double n = static_cast<double>(v.size());
  s.mean = std::accumulate(v.begin(), v.end(), 0.0) / n;
  s.median = median(v);
  double ss = 0;
  for (double x : v)
    ss += (x - s.mean) * (x - s.mean);
  s.stddev = v.size() > 1 ? std::sqrt(ss / (n - 1)) : 0.0;
  s.p95 = quantile(v, 0.95);
  return s;
}

nlohmann::json statsJson(const Stats& s) {
  return {{"mean", s.mean}, {"median", s.median}, {"std", s.stddev}, {"p95", s.p95}};
}

// A uniform double in [0, 1) from the top 53 bits, so the sequence is the same on every
// standard library (std::uniform_real_distribution is not specified bit for bit).
double uniform(std::mt19937_64& rng) {
  return static_cast<double>(rng() >> 11) * 0x1.0p-53;
}

// The benchmark's distribution of constraints, for a pipe of rest length L: bends a pipe can be
// held in. Face B's centre lies in a direction at angle α ~ U[0°, 60°] from A's axis, azimuth
// β ~ U[0°, 360°), at the chord distance d = f·L·sin(α)/α of a circular arc of length f·L,
// f ~ U[0.9, 1.02] (10 % shorter to 2 % longer than the pipe). B's axis has twice the chord's
// yaw and pitch (the arc's end tangent) plus U[−15°, 15°] each: bends up to about 135°, with
// some twist and out-of-plane tilt.
std::vector<PipeConstraint> randomConstraints(double length, int count, unsigned long long seed) {
  std::mt19937_64 rng(seed);
  const double deg = kDegree;
  std::vector<PipeConstraint> out;
  for (int i = 0; i < count; ++i) {
    const double alpha = 60.0 * deg * uniform(rng);
    const double beta = 2.0 * kPi * uniform(rng);
    const double f = 0.9 + 0.12 * uniform(rng);
    const double d = f * length * (alpha > 1e-9 ? std::sin(alpha) / alpha : 1.0);
    PipeConstraint c;
    c.x = d * std::cos(alpha);
    c.y = d * std::sin(alpha) * std::cos(beta);
    c.z = d * std::sin(alpha) * std::sin(beta);
    const double yaw = std::atan2(c.y, c.x), pitch = std::atan2(c.z, std::hypot(c.x, c.y));
    c.theta = 2.0 * yaw + (30.0 * uniform(rng) - 15.0) * deg;
    c.phi = 2.0 * pitch + (30.0 * uniform(rng) - 15.0) * deg;
    out.push_back(c);
  }
  return out;
}

/// A solver on a lattice: the benchmark's unit of comparison.
struct Contender {
  std::string label;  ///< in the table and the JSON: the solver's name, or "newton springs"
  const Lattice* lattice;
  SolverKind kind;
};

struct Run {
  std::string label;
  SolverKind kind;
  std::vector<SolveResult> results;  // positions dropped to keep memory flat

  std::vector<double> times(bool ms = true) const {
    std::vector<double> v;
    for (const auto& r : results)
      v.push_back(r.seconds * (ms ? 1e3 : 1.0));
    return v;
  }
  std::vector<double> iterations() const {
    std::vector<double> v;
    for (const auto& r : results)
      v.push_back(r.iterations);
    return v;
  }
  int converged() const {
    return static_cast<int>(std::count_if(results.begin(), results.end(),
                                          [](const SolveResult& r) { return r.converged(); }));
  }
};

std::vector<Contender> solversOn(const Lattice& lattice, const std::vector<SolverKind>& kinds) {
  std::vector<Contender> out;
  for (SolverKind k : kinds)
    out.push_back({toString(k), &lattice, k});
  return out;
}

// Each contender keeps one ShapeSolver for all cases, as the planner does: the fixed faces are
// the same, so the sparsity pattern and symbolic factorization are shared by every case. A case's
// time is the best of `repeats` solves: solves are deterministic (same iterations, same result),
// so repeating only filters out a shared machine's interference, which otherwise moved the
// scaling exponent between 1.22 and 1.45 from run to run. The contenders' lattices share one
// geometry (they differ in model at most), so one constraint fixes the same masses in each.
std::vector<Run> runCases(const std::vector<Contender>& contenders,
                          const std::vector<PipeConstraint>& constraints,
                          const SolverSettings& base, int repeats) {
  std::vector<Run> runs;
  std::vector<ShapeSolver> solvers;
  for (const Contender& c : contenders) {
    SolverSettings s = base;
    s.kind = c.kind;
    solvers.emplace_back(*c.lattice, s);
    runs.push_back({c.label, c.kind, {}});
  }
  const Lattice& lattice = *contenders.front().lattice;
  for (const PipeConstraint& c : constraints) {
    const FixedMasses fixed = c.fixedMasses(lattice);
    const Positions guess = hermiteGuess(lattice, c);
    for (size_t k = 0; k < contenders.size(); ++k) {  // interleaved: machine noise hits all alike
      SolveResult r = solvers[k].solve(fixed, guess);
      for (int rep = 1; rep < repeats; ++rep)
        r.seconds = std::min(r.seconds, solvers[k].solve(fixed, guess).seconds);
      r.positions.resize(0, 3);
      runs[k].results.push_back(std::move(r));
    }
  }
  return runs;
}

Result<std::vector<SolverKind>> parseKinds(const std::string& text) {
  std::vector<SolverKind> out;
  std::string item;
  std::istringstream in(text);
  while (std::getline(in, item, ',')) {
    auto k = solverKindFromString(item);
    if (!k)
      return Error{"--scaling-solvers: " + k.error().message};
    out.push_back(k.value());
  }
  if (out.empty())
    return Error{"--scaling-solvers: name at least one solver"};
  return out;
}

Result<std::vector<int>> parseSizes(const std::string& text) {
  std::vector<int> sizes;
  std::string item;
  std::istringstream in(text);
  while (std::getline(in, item, ',')) {
    try {
      sizes.push_back(std::stoi(item));
    } catch (const std::exception&) {
      return Error{"--sizes: '" + item + "' is not an integer"};
    }
    if (sizes.back() < 2)
      return Error{"--sizes: every size must be at least 2 masses"};
  }
  return sizes;
}

/// One row per solver: converged count, time and iteration statistics.
void printSolvers(const std::vector<Run>& runs, int cases, nlohmann::json& j) {
  fmt::print("{:<14} {:>10} | {:>9} {:>9} {:>9} {:>9} ms | {:>8} {:>7} {:>8} {:>7} iterations\n",
             "solver", "converged", "mean", "median", "std", "p95", "mean", "median", "std", "p95");
  for (const Run& run : runs) {
    const Stats t = stats(run.times()), it = stats(run.iterations());
    fmt::print(
        "{:<14} {:>4}/{:<5} | {:>9.3f} {:>9.3f} {:>9.3f} {:>9.3f} ms | {:>8.1f} {:>7.1f} {:>8.1f} "
        "{:>7.1f} iterations\n",
        run.label, run.converged(), cases, t.mean, t.median, t.stddev, t.p95, it.mean, it.median,
        it.stddev, it.p95);
    nlohmann::json per_case = nlohmann::json::array();
    for (const auto& r : run.results)
      per_case.push_back({{"status", toString(r.status)},
                          {"seconds", r.seconds},
                          {"iterations", r.iterations},
                          {"energy", r.energy},
                          {"saddle_escapes", r.saddle_escapes}});
    j["solvers"][run.label] = {{"converged", run.converged()},
                               {"converged_fraction", static_cast<double>(run.converged()) / cases},
                               {"time_ms", statsJson(t)},
                               {"iterations", statsJson(it)},
                               {"per_case", std::move(per_case)}};
  }
}

/// Newton against CG case by case: how often both find the same energy, and the speed ratio.
void compareSolvers(const std::vector<Run>& runs, int cases, nlohmann::json& j) {
  int both = 0, same = 0;
  std::vector<double> ratios;
  for (int i = 0; i < cases; ++i) {
    const SolveResult& n = runs[0].results[i];
    const SolveResult& g = runs[1].results[i];
    ratios.push_back(g.seconds / n.seconds);
    if (!n.converged() || !g.converged())
      continue;
    ++both;
    if (std::abs(n.energy - g.energy) <= 1e-6 * std::max(std::abs(n.energy), std::abs(g.energy)))
      ++same;
  }
  const double ratio = stats(ratios).median;
  fmt::print("same energy (relative 1e-6): {}/{} of the cases both converged ({:.0f} %)\n", same,
             both, both ? 100.0 * same / both : 0.0);
  fmt::print("median speed ratio cg/newton: {:.1f}x\n", ratio);
  j["same_energy"] = {{"both_converged", both},
                      {"same", same},
                      {"fraction", both ? static_cast<double>(same) / both : 0.0}};
  j["median_speed_ratio_cg_over_newton"] = ratio;
}

/// Least-squares slope of log y against log x.
double logLogSlope(const std::vector<double>& x, const std::vector<double>& y) {
  const size_t n = x.size();
  double sx = 0, sy = 0, sxx = 0, sxy = 0;
  for (size_t i = 0; i < n; ++i) {
    const double lx = std::log(x[i]), ly = std::log(y[i]);
    sx += lx, sy += ly, sxx += lx * lx, sxy += lx * ly;
  }
  return n > 1 ? (n * sxy - sx * sy) / (n * sxx - sx * sx) : 0.0;
}

/// The same solvers on pipes of these lengths (the spacing kept), and each one's exponent.
Status runScaling(const Lattice& lattice, const std::vector<int>& sizes,
                  const std::vector<SolverKind>& kinds, const SolverSettings& base,
                  const BenchOptions& o, nlohmann::json& j) {
  const auto& dims = lattice.settings().dims;
  fmt::print("scaling: {} constraints per size (seed {}), {}x{} cross-section, spacing kept\n",
             o.scaling_cases, o.seed, dims[1], dims[2]);
  std::vector<std::vector<double>> medians(kinds.size());
  std::vector<double> masses;
  nlohmann::json series = nlohmann::json::array();
  for (int nx : sizes) {
    LatticeSettings ls = lattice.settings();
    ls.dims[0] = nx;
    auto sized = Lattice::create(ls);
    if (!sized)
      return sized.error();
    const auto cs = randomConstraints(sized.value().length(), o.scaling_cases, o.seed);
    const auto sruns = runCases(solversOn(sized.value(), kinds), cs, base, o.repeats);
    masses.push_back(sized.value().massCount());
    nlohmann::json row = {{"nx", nx}, {"masses", sized.value().massCount()}};
    std::string line =
        fmt::format("  {:>4} masses along ({:>5} masses):", nx, sized.value().massCount());
    for (size_t k = 0; k < sruns.size(); ++k) {
      const Stats t = stats(sruns[k].times()), it = stats(sruns[k].iterations());
      medians[k].push_back(t.median);
      line += fmt::format("  {} median {:.3f} ms, {:.0f} iterations, {}/{} converged;",
                          toString(sruns[k].kind), t.median, it.median, sruns[k].converged(),
                          o.scaling_cases);
      row[toString(sruns[k].kind)] = {{"time_ms", statsJson(t)},
                                      {"iterations", statsJson(it)},
                                      {"converged", sruns[k].converged()}};
    }
    fmt::print("{}\n", line);
    series.push_back(row);
  }
  j["scaling"]["series"] = series;
  for (size_t k = 0; k < medians.size(); ++k) {
    const double slope = logLogSlope(masses, medians[k]);
    fmt::print("scaling exponent {}: time ~ masses^{:.2f}\n", toString(kinds[k]), slope);
    j["scaling"]["exponent"][toString(kinds[k])] = slope;
  }
  return Ok{};
}

int runBench(const BenchOptions& o) {
  auto lattice_result = o.pipe.buildLattice();
  if (!lattice_result)
    return badInput(lattice_result.error().message);
  auto base = o.pipe.solverSettings();
  if (!base)
    return badInput(base.error().message);
  if (o.cases < 1)
    return badInput("--cases must be at least 1");
  if (o.repeats < 1)
    return badInput("--repeats must be at least 1");
  if (o.scaling_cases < 1)
    return badInput("--scaling-cases must be at least 1");
  auto scaling_kinds = parseKinds(o.scaling_solvers);
  if (!scaling_kinds)
    return badInput(scaling_kinds.error().message);
  auto sizes = o.no_scaling ? Result<std::vector<int>>(std::vector<int>{}) : parseSizes(o.sizes);
  if (!sizes)
    return badInput(sizes.error().message);

  const Lattice& lattice = lattice_result.value();
  const auto& dims = lattice.settings().dims;
  const auto constraints = randomConstraints(lattice.length(), o.cases, o.seed);
  std::vector<Contender> contenders =
      solversOn(lattice, {SolverKind::kNewton, SolverKind::kConjugateGradient});
  // Another model is timed against the default springs' Newton on the same constraints, in the
  // same run.
  std::optional<Lattice> springs;
  LatticeSettings ls = lattice.settings();
  (void)ls.setModel("springs");
  if (ls.modelName() != lattice.settings().modelName()) {
    springs = Lattice::create(ls).value();  // the same settings passed create() as the model
    contenders.push_back({"newton springs", &*springs, SolverKind::kNewton});
  }
  const auto runs = runCases(contenders, constraints, base.value(), o.repeats);

  nlohmann::json j;
  j["lattice"] = {dims[0], dims[1], dims[2]};
  j["cases"] = o.cases;
  j["seed"] = o.seed;
  j["tolerance"] = base.value().tolerance;
  j["repeats"] = o.repeats;
  fmt::print(
      "bench minimize: {} random constraints on the {}x{}x{} pipe (seed {}), model {}{}, "
      "tolerance {:g} x force scale {:.4g} N, best of {} solves per case\n",
      o.cases, dims[0], dims[1], dims[2], o.seed, lattice.settings().modelName(),
      " (" + lattice.elastic().summary() + ")", base.value().tolerance, lattice.forceScale(),
      o.repeats);
  j["model"] = lattice.settings().modelName();
  printSolvers(runs, o.cases, j);
  compareSolvers(runs, o.cases, j);
  if (springs) {
    const double ratio = stats(runs[0].times()).median / stats(runs[2].times()).median;
    fmt::print("median time ratio newton {} / newton springs: {:.2f}x\n",
               lattice.settings().modelName(), ratio);
    j["median_time_ratio_over_springs_newton"] = ratio;
  }
  if (!sizes.value().empty()) {
    if (Status ok = runScaling(lattice, sizes.value(), scaling_kinds.value(), base.value(), o, j);
        !ok)
      return badInput(ok.error().message);
  }
  if (!o.json.empty()) {
    if (auto ok = writeJsonFile(o.json, j); !ok)
      return badInput(ok.error().message);
    fmt::print("wrote {}\n", o.json);
  }
  return 0;
}

}  // namespace

Runner addBenchMinimizeCommand(CLI::App& bench) {
  auto opts = std::make_shared<BenchOptions>();
  CLI::App* cmd = bench.add_subcommand(
      "minimize", "Minimize random pipe constraints with both solvers; then a scaling series.");
  opts->pipe.add(*cmd);
  cmd->add_option("--cases", opts->cases, "random constraints on the main lattice")
      ->capture_default_str();
  cmd->add_option("--seed", opts->seed, "seed of the constraint distribution")
      ->capture_default_str()
      ->check(seedRange());
  cmd->add_option("--sizes", opts->sizes, "masses along the pipe for the scaling series")
      ->capture_default_str();
  cmd->add_option("--scaling-cases", opts->scaling_cases, "constraints per scaling size")
      ->capture_default_str();
  cmd->add_option("--scaling-solvers", opts->scaling_solvers, "solvers in the scaling series")
      ->capture_default_str();
  cmd->add_option("--repeats", opts->repeats, "time each case as the best of this many solves")
      ->capture_default_str();
  cmd->add_flag("--no-scaling", opts->no_scaling, "skip the scaling series");
  cmd->add_option("--json", opts->json, "write every figure, per case, to this file");
  return [opts]() -> int { return runBench(*opts); };
}

}  // namespace defvol::app
