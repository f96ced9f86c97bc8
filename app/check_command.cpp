// `defvol check SCENARIO`: loads and validates a scenario, builds its world, minimizes the start
// and goal shapes (or every shape of a shapes scenario) and says whether each is valid and why.

#include <fmt/core.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <nlohmann/json.hpp>

#include "app/commands.h"
#include "body/elastic_model.h"
#include "body/initial_guess.h"
#include "output/equilibrium_json.h"
#include "output/json_file.h"
#include "planning/path_measures.h"
#include "scenario/scenario_loader.h"
#include "scenario/scenario_world.h"
#include "solve/configuration_check.h"

namespace defvol::app {

namespace {

struct CheckOptions {
  std::string scenario;
  std::string json;
  std::string model;  ///< empty: the scenario's
  std::string law;    ///< empty: the scenario's (with model fem)
};

/// The scenario's object with --model and --law applied.
Status overrideModel(const CheckOptions& o, LatticeSettings& object) {
  if (!o.model.empty()) {
    if (Status ok = object.setModel(o.model); !ok)
      return Error{"--model: " + ok.error().message};
  }
  if (!o.law.empty())
    return object.setLaw(o.law, "--law");
  return Ok{};
}

/// Clearances beyond this are reported as "at least": the query's cost grows with its radius.
constexpr double kClearanceCap = 1.0;

struct Checked {
  std::string label;
  ConfigurationReport report;
};

/// What every placement is measured against: the obstacles' names, and which is the base an
/// anchored face A rests against (its clearance is the anchor's, fixed: left out of the shape's
/// clearance, as plan's report does).
struct ObstacleSet {
  std::vector<std::string> names;
  std::vector<bool> anchor_base;
};

/// The smallest of the clearances, the anchor's base left out, at most the cap.
double clearanceBesidesTheBase(const std::vector<double>& by_obstacle, const ObstacleSet& set) {
  return defvol::clearanceBesidesTheBase(by_obstacle, set.anchor_base, kClearanceCap);
}

std::string metres(double clearance) {
  return fmt::format("{}{:.4g} m", clearance >= kClearanceCap ? "at least " : "", clearance);
}

/// "ground 0.12 m, rack 0.0345 m, wall 0.002 m (the anchor's base)".
std::string byObstacle(const std::vector<double>& by_obstacle, const ObstacleSet& set) {
  std::string out;
  for (size_t o = 0; o < by_obstacle.size(); ++o) {
    out += fmt::format("{}{} {}{}", o ? ", " : "", set.names[o], metres(by_obstacle[o]),
                       set.anchor_base[o] ? " (the anchor's base)" : "");
  }
  return out;
}

void printReport(const Checked& c, const Scenario& sc, const ObstacleSet& set) {
  const ConfigurationReport& r = c.report;
  const EquilibriumReport& eq = r.equilibrium;
  fmt::print("{}: {}\n", c.label, r.valid() ? "valid" : "NOT VALID");
  fmt::print("  energy      {:.6g} J  (newton: {}, {} iterations, {:.2f} ms)\n", r.solve.energy,
             toString(r.solve.status), r.solve.iterations, r.solve.seconds * 1e3);
  if (r.solve.status == SolveStatus::kInvalidStart) {
    fmt::print("  problem     {}\n", r.verdict.reasons.front());
    return;
  }
  fmt::print("  strain      {:.4g}  (limit {:g})\n", eq.shape.strain_max, sc.problem.limits.strain);
  fmt::print("  curvature   {:.4g} 1/m  (limit {:g} 1/m)\n", eq.shape.curvature_max,
             sc.problem.limits.curvature);
  fmt::print("  stability   {}, smallest eigenvalue {:.4g} N/m\n",
             eq.stable ? "stable" : "UNSTABLE", eq.min_eigenvalue);
  fmt::print("  cells       {} inverted, {}\n", eq.shape.inverted_cells,
             eq.shape.self_intersecting ? "SELF-INTERSECTING" : "no self-intersection");
  if (sc.obstacles.empty()) {
    fmt::print("  obstacles   none\n");
  } else {
    const bool has_base =
        std::find(set.anchor_base.begin(), set.anchor_base.end(), true) != set.anchor_base.end();
    fmt::print("  obstacles   {}, clearance {}{}  (margin {:g} m)\n",
               r.in_collision ? "IN COLLISION" : "no collision",
               metres(clearanceBesidesTheBase(c.report.clearance_by_obstacle, set)),
               has_base ? " besides the anchor's base" : "", sc.problem.clearance);
    fmt::print("  clearances  {}\n", byObstacle(c.report.clearance_by_obstacle, set));
  }
  for (const auto& p : r.verdict.reasons)
    fmt::print("  problem     {}\n", p);
}

nlohmann::json reportJson(const Checked& c, const ObstacleSet& set) {
  const ConfigurationReport& r = c.report;
  const EquilibriumReport& eq = r.equilibrium;
  nlohmann::json j;
  j["name"] = c.label;
  j["valid"] = r.valid();
  j["problems"] = r.verdict.reasons;
  j["status"] = toString(r.solve.status);
  j["iterations"] = r.solve.iterations;
  j["seconds"] = r.solve.seconds;
  j["energy"] = r.solve.energy;
  j.update(equilibriumJson(eq));
  j["in_collision"] = r.in_collision;
  if (c.report.clearance_by_obstacle.empty()) {  // not placed: the shape did not converge
    j["clearance"] = nullptr;
    return j;
  }
  j["clearance"] = clearanceBesidesTheBase(c.report.clearance_by_obstacle, set);
  nlohmann::json by_obstacle = nlohmann::json::array();
  for (size_t o = 0; o < c.report.clearance_by_obstacle.size(); ++o) {
    by_obstacle.push_back({{"name", set.names[o]},
                           {"clearance", c.report.clearance_by_obstacle[o]},
                           {"anchor_base", static_cast<bool>(set.anchor_base[o])}});
  }
  j["clearance_by_obstacle"] = by_obstacle;
  return j;
}

/// The frame each mesh file was read in, one line each: a COLLADA file turned or scaled on
/// import explains a world that looks rotated or a thousand times too large before any shape
/// is blamed. Returns the same for the JSON.
nlohmann::json printMeshFrames(const Scenario& sc) {
  nlohmann::json meshes = nlohmann::json::array();
  for (const Obstacle& ob : sc.obstacles) {
    if (ob.kind != Obstacle::Kind::kMesh)
      continue;
    const std::string file = std::filesystem::path(ob.mesh_path).filename().string();
    std::string then;
    if (ob.scale != Eigen::Vector3d::Ones()) {
      then = ob.scale.x() == ob.scale.y() && ob.scale.y() == ob.scale.z()
                 ? fmt::format("; then the scenario's scale {:g}", ob.scale.x())
                 : fmt::format("; then the scenario's scale [{:g}, {:g}, {:g}]", ob.scale.x(),
                               ob.scale.y(), ob.scale.z());
    }
    const int flat = zeroAreaFaces(ob.mesh);
    fmt::print("mesh {}: {}{}; {} triangles{}\n", file, describe(ob.mesh_frame), then,
               ob.mesh.F.rows(), flat > 0 ? fmt::format(", {} of zero area (kept)", flat) : "");
    meshes.push_back({{"file", ob.mesh_path},
                      {"triangles", ob.mesh.F.rows()},
                      {"zero_area_triangles", flat},
                      {"frame", describe(ob.mesh_frame)},
                      {"unit", ob.mesh_frame.unit},
                      {"unit_stated", ob.mesh_frame.unit_stated},
                      {"scale", {ob.scale.x(), ob.scale.y(), ob.scale.z()}}});
  }
  return meshes;
}

struct CheckRun {
  std::vector<Checked> checked;
  ObstacleSet obstacles;
};

/// The start and goal (a plan) or every shape (a shapes scenario), each minimized, judged and
/// placed; the obstacles they were placed among.
CheckRun checkAll(const Scenario& sc, const Lattice& lattice) {
  CollisionWorld world;
  addObstacles(sc, world);
  CheckRun run;
  for (const Obstacle& ob : sc.obstacles)
    run.obstacles.names.push_back(ob.name);
  run.obstacles.anchor_base = anchorBase(sc.problem, lattice, world);
  world.setBody(lattice.cells(), lattice.rest());
  std::vector<Checked>& checked = run.checked;
  ShapeSolver solver(lattice, SolverSettings{});
  if (sc.kind == Scenario::Kind::kPlan) {
    for (const auto* cfg : {&sc.problem.start, &sc.problem.goal}) {
      const FixedMasses fixed = cfg->constraint.fixedMasses(lattice);
      checked.push_back(
          {cfg == &sc.problem.start ? "start" : "goal",
           checkConfiguration(solver, fixed, hermiteGuess(lattice, cfg->constraint), cfg->pose,
                              &world, sc.problem.limits, sc.problem.clearance, kClearanceCap)});
    }
  } else {
    for (const ShapeCase& shape : sc.shapes) {
      checked.push_back(
          {shape.name, checkConfiguration(solver, shape.fixed, initialShape(lattice, shape),
                                          Eigen::Isometry3d::Identity(), &world, sc.problem.limits,
                                          sc.problem.clearance, kClearanceCap)});
    }
  }
  return run;
}

int runCheck(const CheckOptions& o) {
  Result<Scenario> loaded = loadScenarioShowingProgress(o.scenario);
  if (!loaded)
    return badInput(loaded.error().message);
  Scenario& sc = loaded.value();
  if (Status ok = overrideModel(o, sc.problem.object); !ok)
    return badInput(ok.error().message);
  Result<Lattice> lattice_result = Lattice::create(sc.problem.object);
  assert(lattice_result.ok());  // the loader validated the object
  const Lattice& lattice = lattice_result.value();
  const auto& d = sc.problem.object.dims;
  fmt::print(
      "scenario '{}' ({}): {}, {}x{}x{} masses, {} obstacles{}{}\n", sc.name, sc.path,
      sc.kind == Scenario::Kind::kPlan ? "plan" : "shapes", d[0], d[1], d[2], sc.obstacles.size(),
      sc.kind == Scenario::Kind::kPlan ? (sc.anchored() ? ", anchored" : ", free-flying") : "",
      ", " + lattice.elastic().summary());
  const nlohmann::json meshes = printMeshFrames(sc);
  const CheckRun run = checkAll(sc, lattice);
  bool all_valid = true;
  for (const Checked& c : run.checked) {
    printReport(c, sc, run.obstacles);
    all_valid = all_valid && c.report.valid();
  }
  if (!o.json.empty()) {
    nlohmann::json j;
    j["scenario"] = sc.path;
    j["name"] = sc.name;
    j["kind"] = sc.kind == Scenario::Kind::kPlan ? "plan" : "shapes";
    j["valid"] = all_valid;
    j["meshes"] = meshes;
    j["checked"] = nlohmann::json::array();
    for (const Checked& c : run.checked)
      j["checked"].push_back(reportJson(c, run.obstacles));
    if (auto ok = writeJsonFile(o.json, j); !ok)
      return badInput(ok.error().message);
    fmt::print("wrote {}\n", o.json);
  }
  if (!all_valid) {
    fmt::print("{}: not every {} is valid (see the problems above)\n", sc.path,
               sc.kind == Scenario::Kind::kPlan ? "configuration" : "shape");
  }
  return all_valid ? 0 : 1;
}

}  // namespace

Runner addCheckCommand(CLI::App& parent) {
  auto opts = std::make_shared<CheckOptions>();
  CLI::App* cmd = parent.add_subcommand(
      "check",
      "Load and validate a scenario, minimize its start and goal shapes (or each listed shape) and "
      "report energy, limits, stability, self-intersection, collision and clearance. Exit 0 when "
      "all are valid, 1 when one is not, 2 for a bad file.");
  cmd->add_option("scenario", opts->scenario, "the scenario file (YAML)")->required();
  cmd->add_option("--json", opts->json, "also write the report to this file");
  cmd->add_option("--model", opts->model,
                  "check with this object model instead of the scenario's: springs, paper or fem");
  cmd->add_option("--law", opts->law, "with fem: neo-hookean or stvk (default: the scenario's)");
  return [opts]() -> int { return runCheck(*opts); };
}

}  // namespace defvol::app
