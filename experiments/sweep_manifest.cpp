#include "experiments/sweep_manifest.h"

#include <algorithm>
#include <cassert>
#include <cctype>
#include <filesystem>
#include <limits>
#include <set>

#include "core/input_file.h"
#include "planning/classic_settings.h"
#include "scenario/planner_fields.h"
#include "scenario/yaml_fields.h"

namespace defvol {

namespace {

namespace fs = std::filesystem;
using yaml::Field;
using yaml::Fields;
using yaml::YamlError;

/// The most seeds one manifest lists or ranges over (a million tasks per scenario and setting).
constexpr long long kMaxSeeds = 1'000'000;

std::vector<std::string> readScenarios(const Field& list, const fs::path& folder,
                                       std::vector<SourceLocation>& where) {
  if (!list.isSequence())
    list.fail("not a list", "a list of scenario files, e.g. [../small_post.yaml]");
  std::vector<std::string> files;
  std::set<std::string> seen;
  for (const Field& item : list.items()) {
    const std::string given = item.string();
    std::error_code ec;
    const fs::path resolved = fs::weakly_canonical(folder / given, ec);
    if (ec || !fs::is_regular_file(resolved, ec))
      item.fail("no scenario file " + (folder / given).string(),
                "a path to a scenario file, relative to the manifest's folder");
    if (!seen.insert(resolved.string()).second)
      item.fail("the scenario " + resolved.string() + " is listed twice",
                "each scenario once (its tasks would repeat the same runs)");
    files.push_back(resolved.string());
    where.push_back(item.where());
  }
  if (files.empty())
    list.fail("the list is empty", "at least one scenario file");
  return files;
}

/// `seeds: {first: 1, count: 20}` or `seeds: [3, 7, 11]`.
std::vector<std::uint64_t> readSeeds(const Field& field) {
  std::vector<std::uint64_t> seeds;
  if (field.isMap()) {
    const Fields f(field, {"first", "count"});
    const std::uint64_t first = f.has("first") ? f.get("first").seed() : 1;
    const Field count_field = f.get("count");
    const auto count = static_cast<std::uint64_t>(count_field.integer(1, kMaxSeeds));
    if (!validSeed(first + (count - 1)))
      count_field.fail(
          "the seeds would pass 2^62 (the last is " + std::to_string(first + count - 1) + ")",
          "a smaller first seed or count");
    for (std::uint64_t k = 0; k < count; ++k)
      seeds.push_back(first + k);
    return seeds;
  }
  if (!field.isSequence())
    field.fail("neither a range nor a list", "{first: 1, count: 20} or a list such as [1, 2, 5]");
  std::set<std::uint64_t> seen;
  for (const Field& item : field.items()) {
    const std::uint64_t seed = item.seed();
    if (!seen.insert(seed).second)
      item.fail("seed " + std::to_string(seed) + " is listed twice", "distinct seeds");
    seeds.push_back(seed);
  }
  if (seeds.empty())
    field.fail("the list is empty", "at least one seed");
  if (static_cast<long long>(seeds.size()) > kMaxSeeds)
    field.fail("more than " + std::to_string(kMaxSeeds) + " seeds", "fewer seeds");
  return seeds;
}

/// A setting's name becomes part of an OMPL planner name and a Planner Arena label.
std::string readSettingName(const Field& field) {
  const std::string name = field.string();
  const bool plain = name.size() <= 64 && std::all_of(name.begin(), name.end(), [](char c) {
                       return std::isalnum(static_cast<unsigned char>(c)) || c == '_' || c == '-';
                     });
  if (!plain)
    field.fail("got '" + name + "'", "letters, digits, '_' and '-', at most 64 characters");
  return name;
}

SweepSetting readSetting(const Field& field) {
  const Fields f(field, {"name", "classic", "model", "planner"});
  SweepSetting s;
  s.name = readSettingName(f.get("name"));
  if (f.has("classic"))
    s.classic = f.get("classic").boolean();
  if (f.has("model"))
    s.model = f.get("model").word({"springs", "paper", "fem"});
  if (f.has("planner")) {
    const Field planner = f.get("planner");
    PlannerSettings check;  // keys, types and ranges now, not in the thousandth task
    yaml::readPlanner(planner, check);
    const YAML::Node seed = planner.node()["seed"];
    if (seed)
      planner.child(seed, planner.path() + ".seed")
          .fail("a setting cannot fix the seed", "the seeds under the manifest's 'seeds'");
    s.planner = planner.node();
    s.planner_key = planner.path();
  }
  return s;
}

std::vector<SweepSetting> readSettings(const Field& list) {
  if (!list.isSequence())
    list.fail("not a list", "a list of settings, each with a name");
  std::vector<SweepSetting> settings;
  std::set<std::string> names;
  const std::vector<Field> items = list.items();
  for (size_t i = 0; i < items.size(); ++i) {
    settings.push_back(readSetting(items[i]));
    if (!names.insert(settings.back().name).second)
      items[i]
          .child(items[i].node()["name"], items[i].path() + ".name")
          .fail("the name '" + settings.back().name + "' is used twice", "distinct names");
  }
  if (settings.empty())
    list.fail("the list is empty", "at least one setting, or no 'settings' key");
  return settings;
}

SweepManifest readManifest(const Field& root, const std::string& path) {
  if (!root.node().IsDefined() || root.node().IsNull())
    root.fail("the file is empty", "a sweep manifest mapping (see docs/sweeps.md)");
  const Fields f(
      root, {"name", "description", "scenarios", "seeds", "settings", "time_limit", "threads"});
  SweepManifest m;
  m.path = path;
  m.name = fs::path(path).stem().string();
  if (f.has("name"))
    m.name = readSettingName(f.get("name"));
  if (f.has("description"))
    f.get("description").string();
  std::error_code ec;
  const fs::path folder = fs::absolute(fs::path(path), ec).parent_path();
  m.scenarios = readScenarios(f.get("scenarios"), folder, m.scenario_where);
  m.seeds = readSeeds(f.get("seeds"));
  if (f.has("settings"))
    m.settings = readSettings(f.get("settings"));
  else
    m.settings.push_back(SweepSetting{"default", false, "", YAML::Node(), ""});
  if (f.has("time_limit"))
    m.time_limit = f.get("time_limit").number(0.0, 1e7, true);
  if (f.has("threads"))
    m.threads = static_cast<int>(f.get("threads").integer(1, 1024));
  const double tasks = static_cast<double>(m.scenarios.size()) *
                       static_cast<double>(m.settings.size()) * static_cast<double>(m.seeds.size());
  if (tasks > static_cast<double>(kMaxSweepTasks))
    f.get("seeds").fail(
        "the sweep expands into " + formatNumber(tasks) + " tasks",
        "at most " + std::to_string(kMaxSweepTasks) + " (split it into several manifests)");
  return m;
}

}  // namespace

SweepTask sweepTask(const SweepManifest& m, long long index) {
  assert(index >= 0 && index < m.taskCount());
  const auto seeds = static_cast<long long>(m.seeds.size());
  const auto settings = static_cast<long long>(m.settings.size());
  SweepTask t;
  t.index = index;
  t.seed = m.seeds[static_cast<size_t>(index % seeds)];
  t.setting = static_cast<int>((index / seeds) % settings);
  t.scenario = static_cast<int>(index / seeds / settings);
  return t;
}

Result<SweepManifest> parseSweepManifest(const std::string& text, const std::string& path) {
  try {
    const Field root = yaml::parseYaml(text, &path);
    return readManifest(root, path);
  } catch (const YamlError& e) {
    return Error{e.what()};
  } catch (const YAML::Exception& e) {
    return Error{path + ":" + std::to_string(e.mark.line + 1) + ":" +
                 std::to_string(e.mark.column + 1) + ": " + e.msg};
  }
}

Result<SweepManifest> loadSweepManifest(const std::string& path) {
  Result<std::string> text = readInputFile(path, "sweep manifest", kMaxSweepManifestBytes);
  if (!text)
    return text.error();
  return parseSweepManifest(text.value(), path);
}

Result<PlannerSettings> sweepPlannerSettings(const SweepManifest& m, const SweepTask& task,
                                             const PlannerSettings& scenario_planner) {
  const SweepSetting& setting = m.settings[static_cast<size_t>(task.setting)];
  PlannerSettings s = setting.classic ? classicSettings(scenario_planner) : scenario_planner;
  if (setting.planner.IsMap()) {
    try {
      const yaml::Field planner(setting.planner, setting.planner_key, &m.path,
                                setting.planner.Mark());
      yaml::readPlanner(planner, s);
    } catch (const YamlError& e) {
      return Error{std::string(e.what()) + " (with the scenario " +
                   m.scenarios[static_cast<size_t>(task.scenario)] + ")"};
    }
  }
  if (m.time_limit > 0.0)
    s.time_limit = m.time_limit;
  s.threads = setting.classic ? 1 : m.threads;
  s.seed = task.seed;
  return s;
}

}  // namespace defvol
