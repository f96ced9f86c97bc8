// Sweep manifests: the task numbering every runner and the merge share, the settings a task plans
// with, and a corpus of broken manifests, each refused at its file:line:column.

#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <set>

#include "broken_file_corpus.h"
#include "experiments/sweep_manifest.h"
#include "planning/classic_settings.h"

namespace defvol {
namespace {

namespace fs = std::filesystem;

const std::string kManifest = R"(name: demo
scenarios:
  - small_post.yaml
  - cable_frame.yaml
seeds: {first: 5, count: 4}
time_limit: 12
settings:
  - name: default
  - name: classic
    classic: true
  - name: wide
    model: fem
    planner: {neighbours: 25, extend_query_ends: false}
)";

/// The manifest as if it lay in scenarios/, so its relative paths name the shipped scenarios.
SweepManifest demo() {
  Result<SweepManifest> m =
      parseSweepManifest(kManifest, std::string(SCENARIO_DIR) + "/demo_sweep.yaml");
  EXPECT_TRUE(m.ok()) << m.error().message;
  return m.value();
}

TEST(SweepManifest, ReadsScenariosSettingsSeedsAndLimits) {
  const SweepManifest m = demo();
  EXPECT_EQ(m.name, "demo");
  ASSERT_EQ(m.scenarios.size(), 2u);
  EXPECT_EQ(m.scenarios[0], fs::weakly_canonical(fs::path(SCENARIO_DIR) / "small_post.yaml"));
  EXPECT_TRUE(fs::path(m.scenarios[1]).is_absolute());
  EXPECT_EQ(m.scenario_where[1].line, 4);
  EXPECT_EQ(m.seeds, (std::vector<std::uint64_t>{5, 6, 7, 8}));
  ASSERT_EQ(m.settings.size(), 3u);
  EXPECT_TRUE(m.settings[1].classic);
  EXPECT_EQ(m.settings[2].model, "fem");
  EXPECT_EQ(m.time_limit, 12.0);
  EXPECT_EQ(m.threads, 1);  // array tasks share a node's cores unless told otherwise
  EXPECT_EQ(m.taskCount(), 2 * 3 * 4);
}

TEST(SweepManifest, NoSettingsMeansOneNamedDefault) {
  const Result<SweepManifest> m = parseSweepManifest(
      "scenarios: [small_post.yaml]\nseeds: [3, 1, 2]\n", std::string(SCENARIO_DIR) + "/x.yaml");
  ASSERT_TRUE(m.ok()) << m.error().message;
  ASSERT_EQ(m.value().settings.size(), 1u);
  EXPECT_EQ(m.value().settings[0].name, "default");
  EXPECT_EQ(m.value().name, "x");
  EXPECT_EQ(m.value().seeds, (std::vector<std::uint64_t>{3, 1, 2}));  // the manifest's order
}

// index = (scenario · #settings + setting) · #seeds + seed position: every index once, a
// scenario's tasks contiguous, a setting's seeds in order.
TEST(SweepManifest, TasksAreNumberedScenarioMajorThenSettingThenSeed) {
  const SweepManifest m = demo();
  std::set<std::tuple<int, int, std::uint64_t>> seen;
  for (long long i = 0; i < m.taskCount(); ++i) {
    const SweepTask t = sweepTask(m, i);
    EXPECT_EQ(t.index, i);
    const long long position = std::find(m.seeds.begin(), m.seeds.end(), t.seed) - m.seeds.begin();
    EXPECT_EQ((t.scenario * 3 + t.setting) * 4 + position, i);
    seen.insert({t.scenario, t.setting, t.seed});
  }
  EXPECT_EQ(seen.size(), 24u);
  const SweepTask t = sweepTask(m, 17);  // scenario 1, setting 1, the second seed
  EXPECT_EQ(t.scenario, 1);
  EXPECT_EQ(t.setting, 1);
  EXPECT_EQ(t.seed, 6u);
}

TEST(SweepManifest, ATaskPlansWithTheScenarioThenTheSettingThenTheManifest) {
  const SweepManifest m = demo();
  PlannerSettings scenario;
  scenario.neighbours = 9;
  scenario.time_limit = 99;
  scenario.threads = 4;

  Result<PlannerSettings> plain = sweepPlannerSettings(m, sweepTask(m, 1), scenario);
  ASSERT_TRUE(plain.ok()) << plain.error().message;
  EXPECT_EQ(plain.value().neighbours, 9);
  EXPECT_EQ(plain.value().time_limit, 12.0);
  EXPECT_EQ(plain.value().seed, 6u);
  EXPECT_EQ(plain.value().threads, 1);

  Result<PlannerSettings> classic = sweepPlannerSettings(m, sweepTask(m, 4), scenario);
  ASSERT_TRUE(classic.ok());
  EXPECT_EQ(classic.value().algorithm, classicSettings(scenario).algorithm);
  EXPECT_TRUE(classic.value().connect_within_components);
  EXPECT_FALSE(classic.value().extend_query_ends);
  EXPECT_EQ(classic.value().seed, 5u);

  Result<PlannerSettings> wide = sweepPlannerSettings(m, sweepTask(m, 11), scenario);
  ASSERT_TRUE(wide.ok());
  EXPECT_EQ(wide.value().neighbours, 25);
  EXPECT_FALSE(wide.value().extend_query_ends);
  EXPECT_EQ(wide.value().seed, 8u);
}

// A planner override valid alone can still clash with a scenario's own keys; the task says where.
TEST(SweepManifest, AnOverrideThatClashesWithTheScenarioNamesTheManifestLine) {
  const std::string text =
      "scenarios: [small_post.yaml]\nseeds: {count: 1}\nsettings:\n  - name: a\n"
      "    planner: {end_shape_fraction: 0.4}\n";
  const std::string path = std::string(SCENARIO_DIR) + "/clash.yaml";
  const Result<SweepManifest> m = parseSweepManifest(text, path);
  ASSERT_TRUE(m.ok()) << m.error().message;
  PlannerSettings scenario;
  scenario.corridor_fraction = 0.8;
  const Result<PlannerSettings> s =
      sweepPlannerSettings(m.value(), sweepTask(m.value(), 0), scenario);
  ASSERT_FALSE(s.ok());
  EXPECT_EQ(s.error().message.rfind(path + ":5:", 0), 0u) << s.error().message;
  EXPECT_NE(s.error().message.find("above 1"), std::string::npos) << s.error().message;
}

// tests/data/bad_sweeps: each file's first line is "# expect: LINE:COL: text".
TEST(BrokenSweepManifests, EachGivesItsMessageAtItsLocation) {
  const size_t files = test::expectCorpusMessages(
      fs::path(TEST_DATA_DIR) / "bad_sweeps", [](const std::string& path) {
        const Result<SweepManifest> r = loadSweepManifest(path);
        return r ? std::string() : r.error().message;
      });
  EXPECT_GE(files, 20u);
}

TEST(BrokenSweepManifests, AFolderOrAMissingFileIsRefusedByName) {
  const Result<SweepManifest> folder = loadSweepManifest(TEST_DATA_DIR);
  ASSERT_FALSE(folder.ok());
  EXPECT_NE(folder.error().message.find("directory"), std::string::npos) << folder.error().message;
  const Result<SweepManifest> missing = loadSweepManifest("/no/such/sweep.yaml");
  ASSERT_FALSE(missing.ok());
  EXPECT_NE(missing.error().message.find("/no/such/sweep.yaml"), std::string::npos);
}

}  // namespace
}  // namespace defvol
