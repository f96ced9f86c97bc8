// The defvol binary end to end: exit codes, one-line errors, the JSON it writes, no partial output.

#include <fcntl.h>
#include <gtest/gtest.h>
#include <sys/stat.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <array>
#include <clocale>
#include <cmath>
#include <csignal>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>
#include <string>
#include <vector>

#include "cli_run.h"
#include "render/png_io.h"

namespace {

using defvol::test::CliRun;
using defvol::test::run;
using defvol::test::spawn;

std::filesystem::path scratch(const std::string& name) {
  const auto dir =
      std::filesystem::temp_directory_path() / ("defvol_cli_" + std::to_string(getpid()));
  std::filesystem::create_directories(dir);
  return dir / name;
}

TEST(Cli, MinimizeWritesTheDocumentedJson) {
  const auto path = scratch("shape.json");
  const CliRun r = run("minimize --constraint 0.9,0.3,0,40,0 --json " + path.string());
  ASSERT_EQ(r.code, 0) << r.out;
  EXPECT_NE(r.out.find("converged"), std::string::npos);
  std::ifstream in(path);
  const nlohmann::json j = nlohmann::json::parse(in);
  for (const char* key :
       {"lattice", "spacing", "material", "constraint", "solver", "status", "iterations", "seconds",
        "energy", "grad_norm", "positions", "fixed", "strain_max", "curvature_max",
        "min_eigenvalue", "inverted_cells", "self_intersecting", "within_limits"}) {
    EXPECT_TRUE(j.contains(key)) << key;
  }
  EXPECT_EQ(j["positions"].size(), 21u * 3u * 3u);
  EXPECT_EQ(j["fixed"].size(), 18u);
  EXPECT_EQ(j["status"], "converged");
  EXPECT_NEAR(j["constraint"]["theta"].get<double>(), 40.0 * M_PI / 180.0, 1e-12);
  EXPECT_TRUE(j["material"].contains("lambda") && j["material"].contains("mu") &&
              j["material"].contains("zeta"));
  EXPECT_GT(j["min_eigenvalue"].get<double>(), 0.0);
  EXPECT_FALSE(std::filesystem::exists(path.string() + ".tmp"));
}

TEST(Cli, BadArgumentsGetOneLineAndExitCode2) {
  const auto path = scratch("never.json");
  for (const std::string args :
       {"minimize --nu 0.5", "minimize --lattice 1x3x3", "minimize --lattice 21by3",
        "minimize --constraint 1,2,nan,0,0", "minimize --constraint 1,2,inf,0,0",
        "minimize --constraint 1,2,3", "minimize --size -1,0.1,0.1", "minimize --solver bfgs",
        "minimize --tolerance 0", "minimize --no-such-flag", "minimize --zeta 1",
        "bench minimize --cases 0", "", "bench"}) {
    const CliRun r = run(args + " --json " + path.string());
    EXPECT_EQ(r.code, 2) << args << "\n" << r.out;
    EXPECT_EQ(std::count(r.out.begin(), r.out.end(), '\n'), 1) << args << "\n" << r.out;
    EXPECT_NE(r.out.find("error"), std::string::npos) << args;
    EXPECT_FALSE(std::filesystem::exists(path)) << args;
  }
}

TEST(Cli, EveryVerbHasHelp) {
  for (const std::string verb :
       {"", "minimize", "check", "plan", "run", "render", "figures", "compare", "bench",
        "bench minimize", "bench plan", "bench render", "bench suite"}) {
    const CliRun r = run(verb + " --help");
    EXPECT_EQ(r.code, 0) << verb;
    EXPECT_NE(r.out.find("Usage"), std::string::npos) << verb;
  }
}

TEST(Cli, InvalidShapeExitsWith1) {
  // Face B pulled 30 % beyond the rest length: converges, but breaks the 10 % strain limit.
  const CliRun r = run("minimize --constraint 1.3,0,0,0,0");
  EXPECT_EQ(r.code, 1) << r.out;
  EXPECT_NE(r.out.find("valid: no"), std::string::npos) << r.out;
}

TEST(Cli, BenchMinimizeSmallRun) {
  const auto path = scratch("bench.json");
  const CliRun r =
      run("bench minimize --cases 4 --sizes 11,21 --scaling-cases 2 --json " + path.string());
  ASSERT_EQ(r.code, 0) << r.out;
  EXPECT_NE(r.out.find("median speed ratio"), std::string::npos);
  EXPECT_NE(r.out.find("scaling exponent newton"), std::string::npos);
  std::ifstream in(path);
  const nlohmann::json j = nlohmann::json::parse(in);
  EXPECT_EQ(j["solvers"]["newton"]["per_case"].size(), 4u);
  EXPECT_TRUE(j["scaling"]["exponent"].contains("cg"));
}

// One model switch: minimize, check and bench minimize all take --model fem and --law.
TEST(Cli, TheModelSwitchReachesMinimizeCheckAndBenchMinimize) {
  const auto path = scratch("fem_shape.json");
  CliRun r =
      run("minimize --model fem --law stvk --constraint 0.9,0.3,0,40,0 --json " + path.string());
  ASSERT_EQ(r.code, 0) << r.out;
  EXPECT_NE(r.out.find("model: finite elements (10 quadratic elements), law stvk"),
            std::string::npos)
      << r.out;
  std::ifstream in(path);
  const nlohmann::json j = nlohmann::json::parse(in);
  EXPECT_EQ(j["model"], "fem");
  EXPECT_EQ(j["law"], "stvk");
  EXPECT_EQ(j["status"], "converged");
  EXPECT_EQ(j["inverted_cells"], 0);

  r = run("check " + std::string(SCENARIO_DIR) + "/cable_frame.yaml --model fem");
  ASSERT_EQ(r.code, 0) << r.out;
  EXPECT_NE(r.out.find("finite elements (15 quadratic elements), law neo-hookean"),
            std::string::npos)
      << r.out;
  r = run("check " + std::string(SCENARIO_DIR) + "/pipe_compress_fem.yaml");
  ASSERT_EQ(r.code, 0) << r.out;

  r = run("bench minimize --model fem --cases 3 --no-scaling");
  ASSERT_EQ(r.code, 0) << r.out;
  EXPECT_NE(r.out.find("newton springs    3/3"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("median time ratio newton fem / newton springs"), std::string::npos);

  for (const std::string& bad :
       {std::string("minimize --law rubber"), std::string("minimize --model finite"),
        "check " + std::string(SCENARIO_DIR) + "/cable_frame.yaml --law stvk"}) {
    r = run(bad);
    EXPECT_EQ(r.code, 2) << bad << ": " << r.out;
    EXPECT_EQ(std::count(r.out.begin(), r.out.end(), '\n'), 1) << r.out;
  }
}

// bench fidelity: the stated CalculiX column, the finite elements within 1 % of it on every
// case at 21×3×3; with --calculix and a coarse reference mesh, ccx reruns it when installed.
TEST(Cli, BenchFidelitySetsBothModelsBesideCalculix) {
  const auto path = scratch("fidelity.json");
  CliRun r = run("bench fidelity --json " + path.string());
  ASSERT_EQ(r.code, 0) << r.out;
  std::ifstream in(path);
  const nlohmann::json j = nlohmann::json::parse(in);
  ASSERT_EQ(j["cases"].size(), 5u);
  for (const auto& c : j["cases"]) {
    EXPECT_NEAR(c["fem_ratio"].get<double>(), 1.0, 0.01) << c["case"];
    EXPECT_GT(c["springs"].get<double>(), 2.0 * c["calculix"].get<double>()) << c["case"];
  }
  EXPECT_DOUBLE_EQ(j["cases"][0]["calculix"].get<double>(), 0.14735);

  r = run("bench fidelity --calculix", "", "PATH=/nonexistent ");
  EXPECT_EQ(r.code, 2) << r.out;
  EXPECT_NE(r.out.find("ccx (CalculiX) is not on PATH; install the Debian package calculix-ccx"),
            std::string::npos)
      << r.out;
  if (std::system("command -v ccx > /dev/null 2>&1") != 0)
    GTEST_SKIP() << "ccx is not installed: the rerun is not tested";
  const auto dir = scratch("fidelity_ccx");
  const auto rerun = scratch("fidelity_ccx.json");
  r = run("bench fidelity --calculix --calculix-elements 16x4x4 --calculix-dir " + dir.string() +
          " --json " + rerun.string());
  ASSERT_EQ(r.code, 0) << r.out;
  std::ifstream rin(rerun);
  const nlohmann::json k = nlohmann::json::parse(rin);
  ASSERT_TRUE(k["calculix_rerun"].get<bool>());
  // A 16×4×4 reference (coarser ones fail to converge on the 90° bend) is still the same bar.
  EXPECT_NEAR(k["cases"][0]["calculix"].get<double>() / 0.14735, 1.0, 0.05);
  EXPECT_TRUE(std::filesystem::exists(dir / "case0.inp"));
}

TEST(Cli, CheckValidScenarioExits0AndWritesItsReport) {
  const auto path = scratch("check.json");
  const CliRun r =
      run("check " + std::string(SCENARIO_DIR) + "/small_post.yaml --json " + path.string());
  ASSERT_EQ(r.code, 0) << r.out;
  EXPECT_NE(r.out.find("start: valid"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("goal: valid"), std::string::npos) << r.out;
  std::ifstream in(path);
  const nlohmann::json j = nlohmann::json::parse(in);
  EXPECT_EQ(j["valid"], true);
  ASSERT_EQ(j["checked"].size(), 2u);
  for (const auto& c : j["checked"]) {
    EXPECT_EQ(c["status"], "converged");
    EXPECT_EQ(c["in_collision"], false);
    EXPECT_GT(c["clearance"].get<double>(), 0.005);
  }
}

// As plan's report: the clearance per obstacle, and the shape's clearance with the base an
// anchored face A rests against left out (cable_frame's face A is 2 cm above its base).
TEST(Cli, CheckGivesClearancePerObstacleWithTheAnchorsBaseApart) {
  const auto path = scratch("check_base.json");
  const CliRun r =
      run("check " + std::string(SCENARIO_DIR) + "/cable_frame.yaml --json " + path.string());
  ASSERT_EQ(r.code, 0) << r.out;
  EXPECT_NE(r.out.find("besides the anchor's base"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("base 0.02 m (the anchor's base)"), std::string::npos) << r.out;
  std::ifstream in(path);
  const nlohmann::json j = nlohmann::json::parse(in);
  for (const auto& c : j["checked"]) {
    ASSERT_EQ(c["clearance_by_obstacle"].size(), 3u) << c;
    double besides_base = 1.0;
    int bases = 0;
    for (const auto& o : c["clearance_by_obstacle"]) {
      if (o["anchor_base"].get<bool>()) {
        ++bases;
        EXPECT_EQ(o["name"], "base");
        EXPECT_NEAR(o["clearance"].get<double>(), 0.02, 1e-6);
      } else {
        besides_base = std::min(besides_base, o["clearance"].get<double>());
      }
    }
    EXPECT_EQ(bases, 1);
    EXPECT_EQ(c["clearance"].get<double>(), besides_base);
    EXPECT_GT(besides_base, 0.2);  // the frame, metres away from the base's 2 cm
  }
}

TEST(Cli, CheckSaysWhichConfigurationIsInvalidAndExits1) {
  const CliRun r = run("check " + std::string(TEST_DATA_DIR) + "/scenarios/goal_in_post.yaml");
  EXPECT_EQ(r.code, 1) << r.out;
  EXPECT_NE(r.out.find("start: valid"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("goal: NOT VALID"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("overlaps an obstacle"), std::string::npos) << r.out;
}

// Every file of the broken corpus: exit 2, one line naming the file, and no report written.
TEST(Cli, CheckBrokenScenariosExit2AndWriteNothing) {
  int files = 0;
  for (const auto& e :
       std::filesystem::directory_iterator(std::string(TEST_DATA_DIR) + "/bad_scenarios")) {
    if (e.path().extension() != ".yaml")
      continue;
    ++files;
    const auto out = scratch("bad_" + e.path().stem().string() + ".json");
    const CliRun r = run("check " + e.path().string() + " --json " + out.string());
    EXPECT_EQ(r.code, 2) << e.path() << ": " << r.out;
    EXPECT_EQ(r.out.rfind("defvol: error: " + e.path().string() + ":", 0), 0u) << r.out;
    EXPECT_EQ(std::count(r.out.begin(), r.out.end(), '\n'), 1) << r.out;
    EXPECT_FALSE(std::filesystem::exists(out)) << out;
  }
  EXPECT_GE(files, 25);
}

std::string slurp(const std::filesystem::path& p) {
  std::ifstream in(p, std::ios::binary);
  return std::string(std::istreambuf_iterator<char>(in), {});
}

TEST(Cli, PlanWritesPathAndReportAndRepeatsByteForByte) {
  const auto a = scratch("plan_a"), b = scratch("plan_b");
  const std::string scenario = std::string(SCENARIO_DIR) + "/small_post.yaml";
  const CliRun r = run("plan " + scenario + " --out " + a.string() + " --seed 3");
  ASSERT_EQ(r.code, 0) << r.out;
  EXPECT_NE(r.out.find("solved"), std::string::npos) << r.out;
  ASSERT_EQ(run("plan " + scenario + " --out " + b.string() + " --seed 3").code, 0);
  const std::string path_a = slurp(a / "path.json");
  ASSERT_FALSE(path_a.empty());
  EXPECT_EQ(path_a, slurp(b / "path.json"));

  const nlohmann::json path = nlohmann::json::parse(path_a);
  ASSERT_GE(path["states"].size(), 2u);
  for (const char* key : {"constraint", "position", "quaternion", "energy", "positions"})
    EXPECT_TRUE(path["states"][0].contains(key)) << key;
  EXPECT_EQ(path["states"][0]["positions"].size(), 10u * 3u * 3u);
  const nlohmann::json report = nlohmann::json::parse(slurp(a / "report.json"));
  EXPECT_EQ(report["status"], "solved");
  EXPECT_EQ(report["object"]["model"], "default");
  EXPECT_EQ(report["settings"]["threads"].get<int>() >= 1, true);
  for (const char* key : {"time", "roadmap", "edges", "path"})
    EXPECT_TRUE(report.contains(key));
  for (const char* key : {"minimization", "collision", "corridor", "threads"})
    EXPECT_TRUE(report["time"].contains(key)) << key;
  // The phases are timed on their own: they add up to the total but for the steps between them
  // (a few milliseconds of a plan; 5 % is room for a loaded machine, not for a phase left out).
  double phases = 0.0;
  for (const char* key : {"start_and_goal", "setup", "search", "smoothing", "dense_path"}) {
    ASSERT_TRUE(report["time"].contains(key)) << key;
    EXPECT_GE(report["time"][key].get<double>(), 0.0) << key;
    phases += report["time"][key].get<double>();
  }
  const double total = report["time"]["total"].get<double>();
  EXPECT_LE(phases, total);
  EXPECT_GE(phases, 0.95 * total - 0.01);
  EXPECT_LE(report["time"]["corridor"].get<double>(), report["time"]["setup"].get<double>());
  for (const char* key : {"length", "max_energy", "min_clearance"})
    EXPECT_TRUE(report["path"].contains(key)) << key;
}

TEST(Cli, PlanWithoutAPathExits1AndStillReports) {
  const auto out = scratch("plan_sealed");
  const CliRun r = run("plan " + std::string(TEST_DATA_DIR) + "/scenarios/sealed_goal.yaml --out " +
                       out.string() + " --time-limit 1");
  EXPECT_EQ(r.code, 1) << r.out;
  EXPECT_EQ(nlohmann::json::parse(slurp(out / "report.json"))["status"], "no_path");
  EXPECT_FALSE(std::filesystem::exists(out / "path.json"));
}

TEST(Cli, PlanWithAnInvalidGoalSaysWhichAndWhyBeforePlanning) {
  const auto out = scratch("plan_invalid");
  const CliRun r = run("plan " + std::string(TEST_DATA_DIR) +
                       "/scenarios/goal_in_post.yaml --out " + out.string());
  EXPECT_EQ(r.code, 1) << r.out;
  EXPECT_NE(r.out.find("the goal is not valid: it overlaps an obstacle"), std::string::npos)
      << r.out;
  const nlohmann::json report = nlohmann::json::parse(slurp(out / "report.json"));
  EXPECT_EQ(report["status"], "invalid_goal");
  EXPECT_EQ(report["roadmap"]["nodes"], 0);
}

TEST(Cli, PlanWithABrokenScenarioExits2AndCreatesNothing) {
  const auto out = scratch("plan_broken");
  const CliRun r = run("plan " + std::string(TEST_DATA_DIR) +
                       "/bad_scenarios/seed_zero.yaml --out " + out.string());
  EXPECT_EQ(r.code, 2) << r.out;
  EXPECT_FALSE(std::filesystem::exists(out));
}

TEST(Cli, PlanRejectsAThreadCountOutOfRange) {
  const std::string scenario = std::string(SCENARIO_DIR) + "/small_post.yaml";
  for (const char* threads : {"0", "-1", "257", "two"}) {
    const auto out = scratch("plan_threads");
    const CliRun r = run("plan " + scenario + " --out " + out.string() + " --threads " + threads);
    EXPECT_EQ(r.code, 2) << threads << "\n" << r.out;
    EXPECT_NE(r.out.find("--threads"), std::string::npos) << r.out;
    EXPECT_FALSE(std::filesystem::exists(out)) << threads;
  }
}

TEST(Cli, BenchPlanWritesAnOmplBenchmarkLog) {
  const auto log = scratch("bench.log");
  const CliRun r = run("bench plan " + std::string(SCENARIO_DIR) +
                       "/small_post.yaml --runs 2 --seed 3 --log " + log.string());
  ASSERT_EQ(r.code, 0) << r.out;
  EXPECT_NE(r.out.find("median"), std::string::npos) << r.out;
  std::ifstream in(log);
  std::vector<std::string> lines;
  for (std::string line; std::getline(in, line);)
    lines.push_back(line);
  ASSERT_GT(lines.size(), 20u);
  EXPECT_EQ(lines[0], "OMPL version 1.5.2");
  EXPECT_EQ(lines[1], "Experiment defvol_small_post");
  const auto has = [&](const std::string& l) {
    return std::find(lines.begin(), lines.end(), l) != lines.end();
  };
  EXPECT_TRUE(has("2 runs per planner"));
  EXPECT_TRUE(has("1 enum type"));
  EXPECT_TRUE(has("1 planners"));
  EXPECT_TRUE(has("geometric_QuasiStaticPRM"));
  EXPECT_TRUE(has("12 properties for each run"));
  const auto runs = std::find(lines.begin(), lines.end(), "2 runs");
  ASSERT_NE(runs, lines.end());
  for (int k = 1; k <= 2; ++k) {  // 12 values, each followed by "; "
    const std::string& row = *(runs + k);
    size_t fields = 0;
    for (size_t at = row.find("; "); at != std::string::npos; at = row.find("; ", at + 2))
      ++fields;
    EXPECT_EQ(fields, 12u) << row;
  }
  EXPECT_EQ(*(runs + 3), ".");
}

TEST(Cli, BenchPlanPrintsNoLengthOrEnergyForAPlannerThatSolvedNothing) {
  // A millisecond is too short for any plan: the row's times are lower bounds, and it has no
  // path length or energy to show.
  const auto log = scratch("bench_unsolved.log");
  const CliRun r = run("bench plan " + std::string(SCENARIO_DIR) +
                       "/small_post.yaml --runs 1 --time-limit 0.001 --log " + log.string());
  ASSERT_EQ(r.code, 0) << r.out;
  const size_t row = r.out.find("\ndefvol ");
  ASSERT_NE(row, std::string::npos) << r.out;
  const std::string line = r.out.substr(row + 1, r.out.find('\n', row + 1) - row - 1);
  EXPECT_NE(line.find("0/1"), std::string::npos) << line;
  EXPECT_NE(line.find(">="), std::string::npos) << line;
  EXPECT_EQ(line.find(" 0 "), std::string::npos) << line;  // no zero standing in for a length
  EXPECT_NE(line.find(" - "), std::string::npos) << line;
}

/// The table row of `bench suite` for one scenario, split at whitespace.
std::vector<std::string> suiteRow(const std::string& out, const std::string& name) {
  std::vector<std::string> cells;
  const size_t at = out.find("\n" + name + " ");
  if (at == std::string::npos)
    return cells;
  std::istringstream line(out.substr(at + 1, out.find('\n', at + 1) - at - 1));
  for (std::string cell; line >> cell;)
    cells.push_back(cell);
  return cells;
}

TEST(Cli, BenchSuitePlansEveryScenarioOfAFolderAndWritesOneLogEach) {
  const auto dir = scratch("suite");
  std::filesystem::create_directories(dir);
  std::filesystem::copy_file(std::string(SCENARIO_DIR) + "/small_post.yaml",
                             dir / "small_post.yaml",
                             std::filesystem::copy_options::overwrite_existing);
  const auto logs = scratch("suite_logs");
  const CliRun r =
      run("bench suite --dir " + dir.string() + " --runs 2 --seed 3 --log-dir " + logs.string());
  ASSERT_EQ(r.code, 0) << r.out;
  EXPECT_NE(r.out.find("scenario"), std::string::npos) << r.out;
  for (const char* column : {"solved", "held up", "median s", "p95 s", "worst s", "median length"})
    EXPECT_NE(r.out.find(column), std::string::npos) << column << "\n" << r.out;
  // small_post solves in a few seconds with these seeds (as bench plan's test relies on).
  const std::vector<std::string> row = suiteRow(r.out, "small_post");
  ASSERT_EQ(row.size(), 7u) << r.out;
  EXPECT_EQ(row[1], "2/2") << r.out;
  EXPECT_EQ(row[2], "2/2") << r.out;  // both paths pass the re-check from scratch
  EXPECT_NE(r.out.find("holds up"), std::string::npos) << r.out;  // said per run
  for (int c = 3; c <= 5; ++c) {
    EXPECT_EQ(row[c].find(">="), std::string::npos) << row[c];  // all solved: exact times
    EXPECT_GT(std::stod(row[c]), 0.0) << row[c];
  }
  EXPECT_LE(std::stod(row[3]), std::stod(row[4]));  // median <= p95 <= worst
  EXPECT_LE(std::stod(row[4]), std::stod(row[5]));
  EXPECT_GT(std::stod(row[6]), 0.0);  // a median path length
  std::ifstream in(logs / "small_post.log");
  std::string first, second;
  std::getline(in, first);
  std::getline(in, second);
  EXPECT_EQ(first, "OMPL version 1.5.2");
  EXPECT_EQ(second, "Experiment defvol_small_post");

  // Nothing solved: times are lower bounds and there is no length.
  const CliRun none = run("bench suite --dir " + dir.string() +
                          " --runs 1 --time-limit 0.001 --log-dir " + logs.string());
  ASSERT_EQ(none.code, 0) << none.out;
  const std::vector<std::string> unsolved = suiteRow(none.out, "small_post");
  ASSERT_EQ(unsolved.size(), 7u) << none.out;
  EXPECT_EQ(unsolved[1], "0/1");
  EXPECT_EQ(unsolved[2], "0/0");
  EXPECT_EQ(unsolved[3].rfind(">=", 0), 0u) << unsolved[3];
  EXPECT_EQ(unsolved[6], "-");

  // Every scenario with the finite elements instead of its own model: planned, re-checked.
  const CliRun fem = run("bench suite --dir " + dir.string() + " --runs 1 --seed 3 --model fem " +
                         "--log-dir " + logs.string());
  ASSERT_EQ(fem.code, 0) << fem.out;
  EXPECT_NE(fem.out.find(", model fem"), std::string::npos) << fem.out;
  const std::vector<std::string> fem_row = suiteRow(fem.out, "small_post");
  ASSERT_EQ(fem_row.size(), 7u) << fem.out;
  EXPECT_EQ(fem_row[1], "1/1") << fem.out;
  EXPECT_EQ(fem_row[2], "1/1") << fem.out;

  EXPECT_EQ(run("bench suite --dir /nonexistent/suite").code, 2);
  EXPECT_EQ(run("bench suite --model finite").code, 2);
}

TEST(Cli, CheckSaysWhichFrameEachMeshWasReadIn) {
  const CliRun stl = run("check " + std::string(SCENARIO_DIR) + "/cable_frame.yaml");
  EXPECT_NE(stl.out.find("mesh window_frame.stl: STL, no frame in the file: taken as is"),
            std::string::npos)
      << stl.out;
}

// OMPL.app's meshes are not shipped (assets/ompl_app/README.md): with them copied in, check
// reads Home as COLLADA; without them, it says the mesh is missing and how to get it.
TEST(Cli, CheckOnAnOmplAppSceneReadsColladaOrPointsAtTheCopyScript) {
  const std::string home = std::string(SCENARIO_DIR) + "/ompl_app/home_door.yaml";
  const auto copy = scratch("ompl_app_missing") / "scenarios" / "home_door.yaml";
  std::filesystem::create_directories(copy.parent_path());
  std::filesystem::copy_file(home, copy, std::filesystem::copy_options::overwrite_existing);
  const CliRun missing = run("check " + copy.string());  // ../../assets/ompl_app: absent there
  EXPECT_EQ(missing.code, 2) << missing.out;
  EXPECT_NE(missing.out.find("Home_env.dae' not found"), std::string::npos) << missing.out;
  EXPECT_NE(missing.out.find("tools/copy_ompl_app_meshes.sh OMPLAPP_DIR"), std::string::npos)
      << missing.out;

  if (!std::filesystem::is_regular_file(std::string(SCENARIO_DIR) +
                                        "/../assets/ompl_app/Home_env.dae"))
    GTEST_SKIP() << "OMPL.app's meshes are not in assets/ompl_app/ (not shipped: their licence "
                    "forbids redistribution); copy them with tools/copy_ompl_app_meshes.sh "
                    "OMPLAPP_DIR to check the COLLADA frame message";
  const CliRun r = run("check " + home);
  EXPECT_EQ(r.code, 0) << r.out;
  EXPECT_NE(r.out.find("mesh Home_env.dae: COLLADA, Z_UP, no unit (taken as metres); then the "
                       "scenario's scale 0.01"),
            std::string::npos)
      << r.out;
}

// A mesh that takes long to read says so before and after (here 9 MB, mostly a comment).
TEST(Cli, ALargeMeshShowsItsLoadOnStderr) {
  const auto dir = scratch("large_mesh");
  std::filesystem::create_directories(dir);
  std::ofstream(dir / "big.obj") << "# " << std::string(9 << 20, 'x')
                                 << "\nv 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 3\n";
  std::string text = slurp(std::string(TEST_DATA_DIR) + "/scenarios/sealed_goal.yaml");
  text.replace(text.find("obstacles:"), 10, "obstacles:\n  - {mesh: big.obj, position: [0, 3, 0]}");
  std::ofstream(dir / "large.yaml") << text;
  const CliRun r = run("check " + (dir / "large.yaml").string());
  EXPECT_EQ(r.code, 0) << r.out;
  EXPECT_NE(r.out.find("reading mesh big.obj (9 MB) ..."), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("read mesh big.obj: 1 triangles in"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("1 triangles"), std::string::npos);
}

// Ctrl-C or a scheduler's SIGTERM: the planner stops at its next check, and the report is still
// written.
TEST(Cli, PlanInterruptedStopsCleanlyAndStillReports) {
  for (const int sig : {SIGINT, SIGTERM}) {
    const auto out = scratch("plan_interrupted_" + std::to_string(sig));
    const std::string scenario = std::string(TEST_DATA_DIR) + "/scenarios/sealed_goal.yaml";
    const pid_t pid = spawn({"plan", scenario, "--out", out.string(), "--time-limit", "600"});
    ASSERT_GE(pid, 0);
    // Wait until planning has begun (the output folder exists), then interrupt.
    for (int i = 0; i < 200 && !std::filesystem::exists(out); ++i)
      usleep(10000);
    usleep(300000);
    kill(pid, sig);
    int status = 0;
    ASSERT_EQ(waitpid(pid, &status, 0), pid);
    ASSERT_TRUE(WIFEXITED(status)) << "killed by signal " << sig << " instead of stopping";
    EXPECT_EQ(WEXITSTATUS(status), 1);
    EXPECT_EQ(nlohmann::json::parse(slurp(out / "report.json"))["status"], "interrupted");
  }
}

/// Waits up to `seconds` for `text` to appear in the file; whether it did.
bool waitForText(const std::filesystem::path& file, const std::string& text, double seconds) {
  for (int i = 0; i < seconds * 100; ++i) {
    if (std::filesystem::exists(file) && slurp(file).find(text) != std::string::npos)
      return true;
    usleep(10000);
  }
  return false;
}

/// Sends sig to pid and waits; its exit code, or -1 when it died by a signal.
int interruptAndWait(pid_t pid, int sig) {
  kill(pid, sig);
  int status = 0;
  if (waitpid(pid, &status, 0) != pid || !WIFEXITED(status))
    return -1;
  return WEXITSTATUS(status);
}

/// The names in a folder that end in .tmp (a half-written file).
std::vector<std::string> temporariesIn(const std::filesystem::path& dir) {
  std::vector<std::string> left;
  for (const auto& e : std::filesystem::recursive_directory_iterator(dir))
    if (e.path().extension() == ".tmp")
      left.push_back(e.path().string());
  return left;
}

// Ctrl-C or SIGTERM during a benchmark: it stops, prints the table of the seeds complete before
// it and writes their log (the seed under way dropped from every variant), exit 1.
TEST(Cli, BenchInterruptedKeepsTheCompleteSeeds) {
  for (const int sig : {SIGINT, SIGTERM}) {
    const auto out = scratch("bench_interrupted_" + std::to_string(sig));
    std::filesystem::create_directories(out);
    const std::string scenario = std::string(SCENARIO_DIR) + "/small_post.yaml";
    const auto log = out / "bench.log", printed = out / "stdout.txt";
    const pid_t pid = spawn(
        {"bench", "plan", scenario, "--runs", "1000", "--threads", "1", "--log", log.string()},
        printed.string());
    ASSERT_GE(pid, 0);
    const bool two = waitForText(printed, "seed 2 ", 120.0);
    const int code = interruptAndWait(pid, sig);
    ASSERT_TRUE(two) << slurp(printed);
    EXPECT_EQ(code, 1) << slurp(printed);
    const std::string text = slurp(printed);
    EXPECT_NE(text.find("interrupted: kept the"), std::string::npos) << text;
    EXPECT_NE(text.find("the table and the log hold the"), std::string::npos) << text;
    ASSERT_TRUE(std::filesystem::exists(log));
    EXPECT_NE(slurp(log).find("runs"), std::string::npos);
    EXPECT_TRUE(temporariesIn(out).empty());
  }
}

// Ctrl-C during `figures`: the figures written before it stay, the one being made (here Fig. 6,
// planning a sealed goal) is not written, exit 1.
TEST(Cli, FiguresInterruptedKeepTheFiguresWritten) {
  const auto dir = scratch("figures_interrupted_scenarios"), out = scratch("figures_interrupted");
  std::filesystem::create_directories(dir);
  std::filesystem::copy_file(std::string(SCENARIO_DIR) + "/plate_poke.yaml",
                             dir / "plate_poke.yaml",
                             std::filesystem::copy_options::overwrite_existing);
  std::string sealed = slurp(std::string(TEST_DATA_DIR) + "/scenarios/sealed_goal.yaml");
  sealed.replace(sealed.find("time_limit: 3"), 13, "time_limit: 600");
  std::ofstream(dir / "l_hole.yaml") << sealed;
  const auto printed = out.string() + ".txt";
  const pid_t pid = spawn({"figures", "--out", out.string(), "--only", "3,6", "--scenarios",
                           dir.string(), "--width", "64", "--height", "48"},
                          printed);
  ASSERT_GE(pid, 0);
  const bool planning = waitForText(printed, "Fig. 6: planning", 60.0);
  usleep(500000);
  const int code = interruptAndWait(pid, SIGINT);
  ASSERT_TRUE(planning) << slurp(printed);
  EXPECT_EQ(code, 1) << slurp(printed);
  EXPECT_TRUE(std::filesystem::exists(out / "fig3_plate_poke.png"));
  EXPECT_FALSE(std::filesystem::exists(out / "fig6_l_hole.png"));
  EXPECT_TRUE(temporariesIn(out).empty());
  EXPECT_NE(slurp(printed).find("interrupted; the figures written before it are kept"),
            std::string::npos);
}

// Ctrl-C or SIGTERM while frames are written: no frame (and no .tmp) is left, and the exit is
// an interrupted plan's, 1.
TEST(Cli, RenderInterruptedRemovesTheFramesItWrote) {
  for (const int sig : {SIGINT, SIGTERM}) {
    const auto out = scratch("render_interrupted_" + std::to_string(sig));
    const std::string scenario = std::string(SCENARIO_DIR) + "/small_post.yaml";
    ASSERT_EQ(run("plan " + scenario + " --out " + out.string()).code, 0);
    const std::string path_json = (out / "path.json").string();
    const pid_t pid = spawn({"render", path_json, "--out", out.string(), "--frames", "5000",
                             "--width", "64", "--height", "48", "--no-video"});
    ASSERT_GE(pid, 0);
    const auto third = out / "frames" / "frame_0003.png";
    for (int i = 0; i < 3000 && !std::filesystem::exists(third); ++i)
      usleep(10000);
    ASSERT_TRUE(std::filesystem::exists(third)) << "no frames written within 30 s";
    kill(pid, sig);
    int status = 0;
    ASSERT_EQ(waitpid(pid, &status, 0), pid);
    ASSERT_TRUE(WIFEXITED(status)) << "killed by signal " << sig << " instead of stopping";
    EXPECT_EQ(WEXITSTATUS(status), 1);
    for (const auto& e : std::filesystem::directory_iterator(out / "frames"))
      ADD_FAILURE() << "left behind: " << e.path();
    EXPECT_FALSE(std::filesystem::exists(out / "snapshots.png"));
  }
}

/// Mounts a tmpfs of `size` (e.g. "8m") at mount_point; false without root.
bool mountTmpfs(const std::filesystem::path& mount_point, const std::string& size) {
  std::filesystem::create_directories(mount_point);
  return std::system(
             ("mount -t tmpfs -o size=" + size + " tmpfs " + mount_point.string() + " 2>/dev/null")
                 .c_str()) == 0;
}

// The output folder turned read-only mid-run (a real tmpfs remounted read-only while the plan
// runs): one clear error with the system's reason, exit 2, no file left. Needs root.
TEST(Cli, AReadOnlyOutputFolderMidRunLeavesNoPartialFilesAndSaysWhy) {
  const auto mount_point = scratch("read_only");
  if (!mountTmpfs(mount_point, "8m"))
    GTEST_SKIP() << "cannot mount a tmpfs here (needs root)";
  const auto out = mount_point / "out", printed = scratch("read_only.txt");
  const pid_t pid = spawn({"plan", std::string(TEST_DATA_DIR) + "/scenarios/sealed_goal.yaml",
                           "--out", out.string(), "--time-limit", "4"},
                          printed.string());
  for (int i = 0; i < 500 && !std::filesystem::exists(out); ++i)
    usleep(10000);
  const bool remounted = std::system(("mount -o remount,ro " + mount_point.string()).c_str()) == 0;
  int status = 0;
  waitpid(pid, &status, 0);
  std::vector<std::string> left;
  if (std::filesystem::exists(out))
    for (const auto& e : std::filesystem::directory_iterator(out))
      left.push_back(e.path().filename().string());
  std::system(("umount " + mount_point.string()).c_str());
  ASSERT_TRUE(remounted);
  ASSERT_TRUE(WIFEXITED(status));
  EXPECT_EQ(WEXITSTATUS(status), 2) << slurp(printed);
  EXPECT_NE(slurp(printed).find("Read-only file system"), std::string::npos) << slurp(printed);
  EXPECT_TRUE(left.empty()) << "left behind: " << left.front();
}

// A full disk mid-run (a real 512 kB tmpfs; small_post's path.json is about 1 MB): one clear
// error with the system's reason, exit 2, and neither path.json nor a report saying "solved"
// left. Needs root to mount; skipped without.
TEST(Cli, AFullDiskLeavesNoPartialFilesAndSaysWhy) {
  const auto mount_point = scratch("full_disk");
  if (!mountTmpfs(mount_point, "512k"))
    GTEST_SKIP() << "cannot mount a tmpfs here (needs root)";
  const std::string scenario = std::string(SCENARIO_DIR) + "/small_post.yaml";
  const auto out = mount_point / "out";
  const CliRun r = run("plan " + scenario + " --out " + out.string());
  std::vector<std::string> left;
  for (const auto& e : std::filesystem::directory_iterator(out))
    left.push_back(e.path().filename().string());
  std::system(("umount " + mount_point.string()).c_str());
  EXPECT_EQ(r.code, 2) << r.out;
  EXPECT_NE(r.out.find("No space left on device"), std::string::npos) << r.out;
  EXPECT_TRUE(left.empty()) << "left behind: " << left.front();
}

// The same scenario and seed give the same path.json bytes from another working directory, by
// a relative or an absolute path, and under a locale whose decimal separator is a comma.
TEST(Cli, PathBytesDoNotDependOnTheWorkingDirectoryThePathOrTheLocale) {
  const std::string scenario = std::string(SCENARIO_DIR) + "/small_post.yaml";
  const auto reference = scratch("determinism_reference");
  ASSERT_EQ(run("plan " + scenario + " --out " + reference.string()).code, 0);
  const std::string bytes = slurp(reference / "path.json");
  const auto relative = scratch("determinism_relative");
  const std::string from_scenarios = "cd " + std::string(SCENARIO_DIR) + " && ";
  const CliRun r = run("plan small_post.yaml --out " + relative.string(), "", from_scenarios);
  ASSERT_EQ(r.code, 0) << r.out;
  EXPECT_EQ(slurp(relative / "path.json"), bytes) << "relative path, another directory";
  const bool have_de = std::setlocale(LC_ALL, "de_DE.UTF-8") != nullptr;
  std::setlocale(LC_ALL, "C");
  if (!have_de)
    GTEST_SKIP() << "no de_DE.UTF-8 locale here (tools/install-deps.sh generates it)";
  const auto german = scratch("determinism_de");
  const CliRun de = run("plan " + scenario + " --out " + german.string(), "",
                        "LC_ALL=de_DE.UTF-8 LANG=de_DE.UTF-8 ");
  ASSERT_EQ(de.code, 0) << de.out;
  EXPECT_EQ(slurp(german / "path.json"), bytes) << "under LC_ALL=de_DE.UTF-8";
}

// ---- rendering ---------------------------------------------------------------------------------

defvol::render::Image gradient(int w, int h) {
  defvol::render::Image im(w, h);
  for (int y = 0; y < h; ++y) {
    for (int x = 0; x < w; ++x)
      im.set(x, y, {std::uint8_t(4 * x), std::uint8_t(5 * y), 90, 255});
  }
  return im;
}

TEST(Cli, CompareExitsByToleranceAndSaysWhy) {
  using defvol::render::writePng;
  const auto a = scratch("cmp_a.png"), same = scratch("cmp_same.png"),
             slight = scratch("cmp_slight.png"), very = scratch("cmp_very.png"),
             small = scratch("cmp_small.png"), corrupt = scratch("cmp_corrupt.png"),
             diff = scratch("cmp_diff.png");
  defvol::render::Image im = gradient(60, 40);
  ASSERT_TRUE(writePng(a.string(), im).ok());
  ASSERT_TRUE(writePng(same.string(), im).ok());
  defvol::render::Image s = im;
  for (int x = 0; x < 60; ++x)
    s.pixel(x, 10)[0] = static_cast<std::uint8_t>(s.pixel(x, 10)[0] + 4);
  ASSERT_TRUE(writePng(slight.string(), s).ok());
  defvol::render::Image v = im;
  for (int y = 0; y < 40; ++y) {
    for (int x = 0; x < 30; ++x)
      v.set(x, y, {255, 255, 255, 255});
  }
  ASSERT_TRUE(writePng(very.string(), v).ok());
  ASSERT_TRUE(writePng(small.string(), gradient(50, 40)).ok());
  std::ofstream(corrupt, std::ios::binary) << slurp(a).substr(0, 60);

  CliRun r = run("compare " + a.string() + " " + same.string());
  EXPECT_EQ(r.code, 0) << r.out;
  EXPECT_NE(r.out.find("PSNR              inf"), std::string::npos) << r.out;
  r = run("compare " + a.string() + " " + slight.string() + " --diff " + diff.string());
  EXPECT_EQ(r.code, 0) << r.out;
  EXPECT_NE(r.out.find("max difference    4 / 255"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("within tolerance"), std::string::npos) << r.out;
  EXPECT_TRUE(defvol::render::readPng(diff.string()).ok());
  // The same 4-level change fails a threshold below it on a tight tolerance, or a PSNR floor.
  EXPECT_EQ(
      run("compare " + a.string() + " " + slight.string() + " --threshold 2 --tolerance 0").code,
      1);
  EXPECT_EQ(run("compare " + a.string() + " " + slight.string() + " --min-psnr 80").code, 1);
  r = run("compare " + a.string() + " " + very.string());
  EXPECT_EQ(r.code, 1) << r.out;
  EXPECT_NE(r.out.find("OUTSIDE TOLERANCE"), std::string::npos) << r.out;
  EXPECT_EQ(run("compare " + a.string() + " " + very.string() + " --tolerance 0.6").code, 0);
  for (const std::string& bad : {small.string(), corrupt.string(), scratch("none.png").string()}) {
    r = run("compare " + a.string() + " " + bad + " --diff " + scratch("never.png").string());
    EXPECT_EQ(r.code, 2) << bad << "\n" << r.out;
    EXPECT_EQ(std::count(r.out.begin(), r.out.end(), '\n'), 1) << r.out;
    EXPECT_NE(r.out.find(bad), std::string::npos) << r.out;
  }
  EXPECT_FALSE(std::filesystem::exists(scratch("never.png")));
  EXPECT_NE(run("compare " + a.string() + " " + small.string()).out.find("60x40 and 50x40"),
            std::string::npos);
}

/// tools/gltf/validate.mjs's one-line JSON summary of a .glb (the Khronos glTF validator's
/// counts and what the file animates), echoed for the log; null when it cannot run.
nlohmann::json validateGlb(const std::filesystem::path& glb) {
  const std::string node = NODE_BINARY;
  if (node.empty()) {
    ADD_FAILURE() << "node was not found when CMake configured: install it and the validator "
                     "(tools/install-deps.sh runs npm ci in tools/gltf), then re-run cmake";
    return nullptr;
  }
  const std::string cmd = node + " " + GLTF_VALIDATOR + " " + glb.string() + " 2>&1";
  std::string text;
  FILE* pipe = popen(cmd.c_str(), "r");
  std::array<char, 4096> buf{};
  size_t n;
  while (pipe && (n = fread(buf.data(), 1, buf.size(), pipe)) > 0)
    text.append(buf.data(), n);
  const int status = pipe ? pclose(pipe) : -1;
  std::printf("%s", text.c_str());
  EXPECT_TRUE(WIFEXITED(status) && WEXITSTATUS(status) == 0)
      << text << "(exit status 2: not installed? tools/install-deps.sh runs npm ci in tools/gltf)";
  const nlohmann::json j = nlohmann::json::parse(text, nullptr, false);
  EXPECT_FALSE(j.is_discarded()) << text;
  return j.is_discarded() ? nlohmann::json() : j;
}

/// The validator finds no errors nor warnings, and one animation steps through `frames` frames
/// at 30 frames/s, one scale channel per frame.
void expectValidAnimation(const nlohmann::json& v, int frames, int obstacles) {
  ASSERT_TRUE(v.is_object()) << v;
  EXPECT_EQ(v["errors"], 0) << v["messages"];
  EXPECT_EQ(v["warnings"], 0) << v["messages"];
  EXPECT_EQ(v["meshes"], obstacles + frames) << "one mesh per obstacle and per frame";
  ASSERT_EQ(v["animations"].size(), 1u);
  const nlohmann::json& a = v["animations"][0];
  EXPECT_EQ(a["channels"], frames);
  EXPECT_EQ(a["paths"], nlohmann::json({{"scale", frames}}));
  EXPECT_EQ(a["interpolations"], nlohmann::json({"STEP"}));
  EXPECT_EQ(a["frames"], frames) << "a node turns visible at each frame's time";
  EXPECT_EQ(a["keyTimes"], frames + 1) << "k / 30 s for each frame, and the last one's end";
  EXPECT_NEAR(a["duration"].get<double>(), frames / 30.0, 1e-6) << "as long as the MP4";
}

// `defvol run` on the small scenario, then `defvol render` of the path it wrote.
TEST(Cli, RunPlansAndRendersFramesAndSnapshotsAndRenderRedoesThem) {
  const auto out = scratch("run_small");
  const std::string scenario = std::string(SCENARIO_DIR) + "/small_post.yaml";
  CliRun r = run("run " + scenario + " --out " + out.string() + " --frames 6 --no-video --gltf " +
                 (out / "path.glb").string());
  ASSERT_EQ(r.code, 0) << r.out;
  EXPECT_NE(r.out.find("pictures: "), std::string::npos) << r.out;
  expectValidAnimation(validateGlb(out / "path.glb"), 6, 1);
  for (const char* f : {"path.json", "report.json", "snapshots.png"})
    EXPECT_TRUE(std::filesystem::exists(out / f)) << f;
  for (int i = 0; i < 6; ++i) {
    const auto frame = out / "frames" / ("frame_000" + std::to_string(i) + ".png");
    auto im = defvol::render::readPng(frame.string());
    ASSERT_TRUE(im.ok()) << frame;
    EXPECT_EQ(im.value().width, 320);  // the scenario's render size
    EXPECT_EQ(im.value().height, 240);
  }
  EXPECT_FALSE(std::filesystem::exists(out / "frames" / "frame_0006.png"));
  const nlohmann::json path = nlohmann::json::parse(slurp(out / "path.json"));
  EXPECT_TRUE(path.contains("scenario_file"));

  // Fewer frames into the same folder: the stale ones go; panels for the figure.
  const auto again = scratch("render_small");
  r = run("render " + (out / "path.json").string() + " --out " + again.string() +
          " --frames 3 --style panels --snapshots 3 --width 200 --height 150 --strain-colours");
  ASSERT_EQ(r.code, 0) << r.out;
  EXPECT_NE(r.out.find("wrote 3 frames"), std::string::npos) << r.out;
  auto snap = defvol::render::readPng((again / "snapshots.png").string());
  ASSERT_TRUE(snap.ok());
  EXPECT_EQ(snap.value().width, 200);
  r = run("render " + (out / "path.json").string() + " --out " + out.string() +
          " --frames 2 --no-video");
  ASSERT_EQ(r.code, 0) << r.out;
  EXPECT_TRUE(std::filesystem::exists(out / "frames" / "frame_0001.png"));
  EXPECT_FALSE(std::filesystem::exists(out / "frames" / "frame_0002.png"));
}

/// What ffprobe says of an MP4's first video stream and its container, as JSON; "" when
/// ffprobe cannot be run.
std::string probeVideo(const std::filesystem::path& mp4) {
  std::string json;
  const std::string cmd =
      "ffprobe -v error -select_streams v:0 -count_frames -show_entries "
      "stream=codec_name,pix_fmt,nb_read_frames,width,height -show_entries format=duration "
      "-of json " +
      mp4.string() + " 2>/dev/null";
  FILE* pipe = popen(cmd.c_str(), "r");
  if (!pipe)
    return "";
  std::array<char, 4096> buf{};
  size_t n;
  while ((n = fread(buf.data(), 1, buf.size(), pipe)) > 0)
    json.append(buf.data(), n);
  return pclose(pipe) == 0 ? json : "";
}

/// Whether ffmpeg and ffprobe are on PATH.
bool haveFfmpeg() {
  return std::system("command -v ffmpeg >/dev/null && command -v ffprobe >/dev/null") == 0;
}

// Without ffmpeg on PATH the render says so and succeeds; a failing ffmpeg (a stand-in that
// writes half a file and exits 3) is reported, and neither its partial output nor an MP4 is
// left. Then the real ffmpeg on an odd size: an H.264 MP4 in yuv420p (what every player opens),
// its sides made even, one video frame per PNG, at 30 frames/s.
TEST(Cli, RenderMakesAnH264Mp4WithFfmpegAndSaysSoWithout) {
  const auto out = scratch("mp4_run");
  const std::string scenario = std::string(SCENARIO_DIR) + "/small_post.yaml";
  ASSERT_EQ(run("plan " + scenario + " --out " + out.string()).code, 0);
  const std::string args = "render " + (out / "path.json").string() + " --out " + out.string() +
                           " --frames 7 --width 65 --height 49";
  const auto bin = scratch("stand_in_bin");
  std::filesystem::create_directories(bin);
  const auto with_path = [&](const std::string& path) {
    return run(args, "", "PATH=" + path + " ");
  };
  CliRun r = with_path(bin.string());  // a PATH with no ffmpeg on it
  ASSERT_EQ(r.code, 0) << r.out;
  EXPECT_NE(r.out.find("ffmpeg is not installed"), std::string::npos) << r.out;
  EXPECT_FALSE(std::filesystem::exists(out / "animation.mp4"));

  std::ofstream(bin / "ffmpeg") << "#!/bin/sh\nfor a in \"$@\"; do last=\"$a\"; done\n"
                                   "echo half an mp4 > \"$last\"\nexit 3\n";
  std::filesystem::permissions(bin / "ffmpeg", std::filesystem::perms::owner_all);
  r = with_path(bin.string() + ":$PATH");
  EXPECT_EQ(r.code, 0) << r.out;
  EXPECT_NE(r.out.find("ffmpeg failed (exit status 3)"), std::string::npos) << r.out;
  EXPECT_FALSE(std::filesystem::exists(out / "animation.mp4"));
  EXPECT_FALSE(std::filesystem::exists(out / "animation.tmp.mp4"));
  EXPECT_TRUE(std::filesystem::exists(out / "frames" / "frame_0006.png"));
  // ffmpeg is a declared dependency (tools/install-deps.sh): without it this fails, unless
  // DEFVOL_NO_FFMPEG=1 says the machine lacks it on purpose.
  if (!haveFfmpeg()) {
    if (const char* no = std::getenv("DEFVOL_NO_FFMPEG"); no && std::string(no) == "1")
      GTEST_SKIP() << "DEFVOL_NO_FFMPEG=1: no ffmpeg here, the MP4 itself is not checked";
    FAIL() << "ffmpeg and ffprobe are not on PATH: run tools/install-deps.sh (or set "
              "DEFVOL_NO_FFMPEG=1 to skip the MP4 check on a machine without them)";
  }
  r = run(args);
  ASSERT_EQ(r.code, 0) << r.out;
  EXPECT_NE(r.out.find("animation.mp4"), std::string::npos) << r.out;
  EXPECT_FALSE(std::filesystem::exists(out / "animation.tmp.mp4"));
  const std::string probed = probeVideo(out / "animation.mp4");
  ASSERT_FALSE(probed.empty()) << "ffprobe could not read " << (out / "animation.mp4");
  const nlohmann::json probe = nlohmann::json::parse(probed);
  const nlohmann::json& stream = probe["streams"].at(0);
  EXPECT_EQ(stream["codec_name"], "h264") << probed;
  EXPECT_EQ(stream["pix_fmt"], "yuv420p") << probed;
  EXPECT_EQ(stream["width"], 64) << probed;
  EXPECT_EQ(stream["height"], 48) << probed;
  EXPECT_EQ(std::stoi(stream["nb_read_frames"].get<std::string>()), 7) << probed;
  // 7 frames at 30 frames/s; the container may round the last frame's length, so within one.
  const double duration = std::stod(probe["format"]["duration"].get<std::string>());
  EXPECT_NEAR(duration, 7.0 / 30.0, 1.0 / 30.0) << probed;

  // A later run whose ffmpeg fails leaves no stale MP4 beside frames it does not show.
  r = with_path(bin.string() + ":$PATH");
  EXPECT_NE(r.out.find("ffmpeg failed (exit status 3)"), std::string::npos) << r.out;
  EXPECT_FALSE(std::filesystem::exists(out / "animation.mp4"));
}

// `render --gltf` of a stored path: one .glb that the Khronos validator passes, the same bytes
// on a second export; without PNG frames (--no-frames) it still holds every frame.
TEST(Cli, RenderGltfPassesTheKhronosValidator) {
  const auto out = scratch("gltf_render");
  const std::string path = std::string(TEST_DATA_DIR) +
                           "/fuzz_seeds/path_json/small_post_3_states.json --scenario " +
                           std::string(SCENARIO_DIR) + "/small_post.yaml";
  const auto glb = out / "small_post.glb";
  CliRun r = run("render " + path + " --out " + out.string() +
                 " --frames 5 --no-frames --strain-colours --gltf " + glb.string());
  ASSERT_EQ(r.code, 0) << r.out;
  EXPECT_NE(r.out.find("wrote " + glb.string() +
                       " (5 frames at 30 frames/s, 1 obstacle, "
                       "strain colours"),
            std::string::npos)
      << r.out;
  EXPECT_FALSE(std::filesystem::exists(out / "frames"));
  expectValidAnimation(validateGlb(glb), 5, 1);
  const auto again = out / "again.glb";
  r = run("render " + path + " --out " + out.string() +
          " --frames 5 --no-frames --strain-colours --gltf " + again.string());
  ASSERT_EQ(r.code, 0) << r.out;
  EXPECT_EQ(slurp(again), slurp(glb)) << "same input, same bytes";
}

TEST(Cli, GltfTargetsThatCannotBeWrittenExit2AndWriteNoFile) {
  const std::string path = std::string(TEST_DATA_DIR) +
                           "/fuzz_seeds/path_json/small_post_3_states.json --scenario " +
                           std::string(SCENARIO_DIR) + "/small_post.yaml --frames 2 --no-video";
  const auto dir_glb = scratch("a_folder.glb");
  std::filesystem::create_directories(dir_glb);
  const auto a_file = scratch("gltf_parent_is_a_file");
  std::ofstream(a_file) << "x";
  for (const auto& [target, says] : std::vector<std::pair<std::string, std::string>>{
           {scratch("path.gltf").string(), "must end in .glb"},
           {dir_glb.string(), "is a directory, not a file"},
           {(a_file / "x.glb").string(),
            "cannot create directory " + a_file.string() + ": Not a directory"}}) {
    const auto out = scratch("gltf_never");
    const CliRun r = run("render " + path + " --out " + out.string() + " --gltf " + target);
    EXPECT_EQ(r.code, 2) << r.out;
    EXPECT_NE(r.out.find("--gltf: "), std::string::npos) << r.out;
    EXPECT_NE(r.out.find(says), std::string::npos) << r.out;
    EXPECT_EQ(std::count(r.out.begin(), r.out.end(), '\n'), 1) << r.out;
    EXPECT_FALSE(std::filesystem::exists(out / "frames")) << "the .glb is written first";
    std::filesystem::remove_all(out);
  }
  EXPECT_FALSE(std::filesystem::exists(scratch("path.gltf")));
  EXPECT_TRUE(std::filesystem::is_directory(dir_glb));
  const CliRun r = run("run " + std::string(SCENARIO_DIR) + "/plate_poke.yaml --out " +
                       scratch("gltf_shapes").string() + " --gltf " + scratch("s.glb").string());
  EXPECT_EQ(r.code, 2) << r.out;
  EXPECT_NE(r.out.find("is a shapes scenario: it has no path to animate"), std::string::npos)
      << r.out;
  EXPECT_FALSE(std::filesystem::exists(scratch("gltf_shapes")));
}

TEST(Cli, RenderWithBadInputExits2AndCreatesNothing) {
  const auto broken = scratch("broken_path.json");
  std::ofstream(broken) << "{\"lattice\": [10, 3, 3], \"spacing\": [0.05, 0.02, 0.02], "
                           "\"states\": [{\"constraint\": {\"x\": 1}}]}";
  const auto not_json = scratch("not_json.json");
  std::ofstream(not_json) << "states: [";
  const auto wrong_lattice = scratch("wrong_lattice.json");
  std::ofstream(wrong_lattice)
      << R"({"lattice": [4, 2, 2], "spacing": [0.1, 0.1, 0.1], "states": [{"constraint":
         {"x": 0.3, "y": 0, "z": 0, "theta": 0, "phi": 0}, "position": [0, 0, 0],
         "quaternion": [1, 0, 0, 0], "positions": [)";
  for (int m = 0; m < 16; ++m)
    std::ofstream(wrong_lattice, std::ios::app) << (m ? "," : "") << "[0, 0, 0]";
  std::ofstream(wrong_lattice, std::ios::app) << "]}]}";
  const std::string small = " --scenario " + std::string(SCENARIO_DIR) + "/small_post.yaml";
  for (const auto& [file, expected] : std::vector<std::pair<std::string, std::string>>{
           {broken.string() + small, "states[0].constraint: 'y' is missing"},
           {not_json.string() + small, "not valid JSON"},
           {wrong_lattice.string() + small, "holds a 4x2x2 lattice"},
           {wrong_lattice.string(), "does not name its scenario file"},
           {scratch("no_such_path.json").string(), "path.json not found"}}) {
    const auto out = scratch("render_never");
    const CliRun r = run("render " + file + " --out " + out.string());
    EXPECT_EQ(r.code, 2) << file << "\n" << r.out;
    EXPECT_NE(r.out.find(expected), std::string::npos) << r.out;
    EXPECT_EQ(std::count(r.out.begin(), r.out.end(), '\n'), 1) << r.out;
    EXPECT_FALSE(std::filesystem::exists(out));
  }
}

// Issue 12's first classes: no exception escapes a verb (a material that overflows a double, a
// number beyond one in path.json), and an input that is not a file is named as what it is (a
// FIFO would have hung the reader). Each ends in one line and exit 2, and creates nothing.
TEST(Cli, HostileInputsEndInOneLineAndExit2NeverAnAbortOrAHang) {
  const auto dir = scratch("a_directory");
  std::filesystem::create_directories(dir);
  const auto fifo = scratch("a_fifo");
  std::filesystem::remove(fifo);
  ASSERT_EQ(mkfifo(fifo.c_str(), 0600), 0);
  const auto huge = scratch("huge_number.json");
  std::ofstream(huge) << R"({"lattice": [2, 2, 2], "spacing": [1e999, 0.1, 0.1], "states": []})";
  const auto png = scratch("fine.png");
  ASSERT_TRUE(defvol::render::writePng(png.string(), gradient(4, 4)));
  const std::string small = " --scenario " + std::string(SCENARIO_DIR) + "/small_post.yaml";
  const auto out = scratch("hostile_never");
  for (const auto& [args, expected] : std::vector<std::pair<std::string, std::string>>{
           {"minimize -E 1e300", "too stiff for double precision"},
           {"plan " + std::string(SCENARIO_DIR) + "/small_post.yaml --time-limit nan --out " +
                out.string(),
            "a time limit is a number of seconds"},
           {"bench plan " + std::string(SCENARIO_DIR) + "/small_post.yaml --time-limit -1",
            "a time limit is a number of seconds"},
           {"plan " + std::string(SCENARIO_DIR) + "/small_post.yaml --seed -1 --out " +
                out.string(),
            "a seed is a whole number from 1"},
           {"run " + std::string(SCENARIO_DIR) +
                "/small_post.yaml --seed 18446744073709551616 "
                "--out " +
                out.string(),
            "a seed is a whole number from 1"},
           {"minimize -E 1e200", "divide Young's modulus"},
           {"minimize -E 1e-310", "too soft for double precision"},
           {"minimize --nu ''", "--nu: expected a finite number, got ''"},
           {"minimize --size 1,0.1,0.1 --spacing 0.1,0.1,0.1", "--size excludes --spacing"},
           {"minimize --constraint 1e300,0,0,0,0", "over a thousand times the object's length"},
           {"minimize --constraint 0.8,0,0,1e12,0", "theta is 1e+12 degrees"},
           {"minimize --constraint 0.8,0,0,0,95", "phi is 95 degrees"},
           {"minimize --lattice 1000000x3x3",
            "9000000 masses, above the cap of 1000000; use fewer masses per axis, or raise the "
            "cap (scenario key caps.masses, option --max-masses)"},
           {"minimize --lattice 5x3x3 --max-masses 44", "45 masses, above the cap of 44"},
           {"render " + dir.string() + small + " --out " + out.string(), "is a directory"},
           {"render " + fifo.string() + small + " --out " + out.string(), "is a FIFO"},
           {"render " + huge.string() + small + " --out " + out.string(), "not valid JSON"},
           {"check " + dir.string(), "the scenario file is a directory"},
           {"check /dev/zero", "the scenario file is a character device"},
           {"plan " + fifo.string() + " --out " + out.string(), "the scenario file is a FIFO"},
           {"compare " + dir.string() + " " + png.string(), "the PNG image is a directory"},
           {"compare " + png.string() + " " + fifo.string(), "the PNG image is a FIFO"}}) {
    const CliRun r = run(args);
    EXPECT_EQ(r.code, 2) << args << "\n" << r.out;
    EXPECT_NE(r.out.find(expected), std::string::npos) << args << "\n" << r.out;
    EXPECT_EQ(std::count(r.out.begin(), r.out.end(), '\n'), 1) << args << "\n" << r.out;
    EXPECT_FALSE(std::filesystem::exists(out)) << args;
  }
  std::filesystem::remove(fifo);
}

// Outputs that cannot be written: a folder or a FIFO named as a file (renaming over a device
// node would replace it), a full standard output. (A scenario name that would write outside
// out/ is in the bad-scenario corpus.)
TEST(Cli, OutputsThatCannotBeWrittenAreRefusedAndNothingIsReplaced) {
  const auto dir = scratch("json_is_a_directory");
  std::filesystem::create_directories(dir);
  const auto fifo = scratch("json_is_a_fifo");
  std::filesystem::remove(fifo);
  ASSERT_EQ(mkfifo(fifo.c_str(), 0600), 0);
  for (const auto& [target, what] : std::vector<std::pair<std::string, std::string>>{
           {dir.string(), "it is a directory, not a file"},
           {fifo.string(), "it is a FIFO (named pipe), not a file"}}) {
    const CliRun r = run("minimize --json " + target);
    EXPECT_EQ(r.code, 2) << r.out;
    EXPECT_NE(r.out.find(what), std::string::npos) << r.out;
  }
  EXPECT_TRUE(std::filesystem::is_directory(dir));
  EXPECT_EQ(std::filesystem::status(fifo).type(), std::filesystem::file_type::fifo);
  std::filesystem::remove(fifo);

  for (const std::string& args :
       {std::string("minimize"), "check " + std::string(SCENARIO_DIR) + "/small_post.yaml"}) {
    const CliRun full = run(args, "/dev/full");
    EXPECT_EQ(full.code, 2) << args << "\n" << full.out;
    EXPECT_NE(full.out.find("cannot write to standard output: No space left on device"),
              std::string::npos)
        << args << "\n"
        << full.out;
  }
}

TEST(Cli, RunWithoutAPathExits1AndRendersNothing) {
  const auto out = scratch("run_sealed");
  const CliRun r = run("run " + std::string(TEST_DATA_DIR) + "/scenarios/sealed_goal.yaml --out " +
                       out.string() + " --time-limit 1");
  EXPECT_EQ(r.code, 1) << r.out;
  EXPECT_TRUE(std::filesystem::exists(out / "report.json"));
  EXPECT_FALSE(std::filesystem::exists(out / "frames"));
  EXPECT_FALSE(std::filesystem::exists(out / "snapshots.png"));
}

TEST(Cli, FiguresOfShapesAndRunOfAShapesScenario) {
  const auto out = scratch("figures");
  CliRun r = run("figures --only 3,4 --width 320 --height 240 --out " + out.string());
  ASSERT_EQ(r.code, 0) << r.out;
  for (const char* f : {"fig3_plate_poke.png", "fig4_pipe_compress.png"}) {
    auto im = defvol::render::readPng((out / f).string());
    ASSERT_TRUE(im.ok()) << f;
    EXPECT_EQ(im.value().width, 320);
  }
  EXPECT_FALSE(std::filesystem::exists(out / "fig5_cable_frame.png"));
  EXPECT_EQ(run("figures --only 7 --out " + out.string()).code, 2);
  const auto shapes = scratch("run_shapes");
  r = run("run " + std::string(SCENARIO_DIR) + "/plate_poke.yaml --width 160 --height 120 --out " +
          shapes.string());
  ASSERT_EQ(r.code, 0) << r.out;
  EXPECT_TRUE(std::filesystem::exists(shapes / "snapshots.png"));
}

TEST(Cli, BenchRenderReportsFramesPerSecond) {
  const CliRun r = run("bench render --frames 4 --width 160 --height 120");
  ASSERT_EQ(r.code, 0) << r.out;
  EXPECT_NE(r.out.find("frames/s"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("4x MSAA"), std::string::npos) << r.out;
  // Render-only, then both frames-to-disk paths and their ratio, measured in the one run.
  EXPECT_NE(r.out.find("render + read back: "), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("frames to disk, old path ("), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("frames to disk, new path ("), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("x the old path"), std::string::npos) << r.out;
}

}  // namespace
