// The defvol binary end to end: exit codes, one-line errors, the JSON it writes, no partial output.

#include <gtest/gtest.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <string>

namespace {

struct CliRun {
  int code = -1;
  std::string out;  // stdout and stderr together
};

CliRun run(const std::string& args) {
  CliRun r;
  const std::string cmd = std::string(DEFVOL_BINARY) + " " + args + " 2>&1";
  FILE* pipe = popen(cmd.c_str(), "r");
  if (!pipe)
    return r;
  std::array<char, 4096> buf{};
  size_t n;
  while ((n = fread(buf.data(), 1, buf.size(), pipe)) > 0)
    r.out.append(buf.data(), n);
  const int status = pclose(pipe);
  r.code = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  return r;
}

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
  for (const std::string verb : {"", "minimize", "bench", "bench minimize"}) {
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

}  // namespace
