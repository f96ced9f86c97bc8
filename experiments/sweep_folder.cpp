#include "experiments/sweep_folder.h"

#include <signal.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <cstring>
#include <filesystem>

#include "core/atomic_file.h"
#include "core/host_name.h"
#include "core/input_file.h"
#include "output/json_file.h"

namespace defvol {

namespace {

namespace fs = std::filesystem;

/// host.pid: unique among the runners sharing the folder at one time.
std::string processTag() {
  return hostName() + "." + std::to_string(getpid());
}

std::string plannerYaml(const SweepSetting& s) {
  if (!s.planner.IsMap())
    return "";
  YAML::Emitter out;
  out << YAML::Flow << s.planner;
  return out.c_str();
}

/// The sweep a folder holds is its content — scenarios, settings, seeds, limits — not where its
/// manifest lies: a manifest copied or moved keeps its results.
nlohmann::json identity(nlohmann::json plan) {
  plan.erase("manifest");
  return plan;
}

/// The first top-level key in which a and b differ, for the message.
std::string firstDifference(const nlohmann::json& a, const nlohmann::json& b) {
  for (const auto& [key, value] : a.items()) {
    if (!b.contains(key) || b[key] != value)
      return key;
  }
  for (const auto& [key, value] : b.items()) {
    if (!a.contains(key))
      return key;
  }
  return "";
}

/// The pid of a scratch folder name ".I.HOST.PID" written on this host, or 0 for any other name
/// (a host name may itself hold dots: the pid is after the last one).
pid_t scratchPidOnThisHost(const std::string& name, const std::string& host) {
  const size_t second_dot = name.find('.', 1);
  const size_t last_dot = name.rfind('.');
  if (name.size() < 2 || name[0] != '.' || second_dot == std::string::npos ||
      last_dot <= second_dot || name.compare(second_dot + 1, last_dot - second_dot - 1, host) != 0)
    return 0;
  const std::string index = name.substr(1, second_dot - 1);
  const std::string pid = name.substr(last_dot + 1);
  const auto digits = [](const std::string& t) {
    return !t.empty() && t.size() <= 18 &&
           std::all_of(t.begin(), t.end(), [](char c) { return c >= '0' && c <= '9'; });
  };
  if (!digits(index) || !digits(pid) || pid.size() > 9)
    return 0;
  return static_cast<pid_t>(std::stol(pid));
}

/// Whether a process with this pid exists here (kill's EPERM: it does, another user's).
bool processExists(pid_t pid) {
  return kill(pid, 0) == 0 || errno != ESRCH;
}

}  // namespace

std::string sweepTaskFolder(const std::string& dir, long long index) {
  return (fs::path(dir) / "tasks" / std::to_string(index)).string();
}

std::string sweepFailureFile(const std::string& dir, long long index) {
  return (fs::path(dir) / "failed" / (std::to_string(index) + ".txt")).string();
}

bool sweepTaskComplete(const std::string& dir, long long index) {
  std::error_code ec;
  return fs::is_regular_file(fs::path(sweepTaskFolder(dir, index)) / "task.json", ec);
}

nlohmann::json readTaskRecord(const std::string& dir, long long index) {
  Result<std::string> text = readInputFile(
      (fs::path(sweepTaskFolder(dir, index)) / "task.json").string(), "task.json", 1u << 20);
  const nlohmann::json j = text ? nlohmann::json::parse(text.value(), nullptr, false) : nullptr;
  return j.is_object() ? j : nlohmann::json();
}

nlohmann::json sweepPlanJson(const SweepManifest& m) {
  nlohmann::json settings = nlohmann::json::array();
  for (const SweepSetting& s : m.settings)
    settings.push_back({{"name", s.name},
                        {"classic", s.classic},
                        {"model", s.model},
                        {"planner", plannerYaml(s)}});
  return {{"format", "defvol sweep 1"},
          {"name", m.name},
          {"manifest", fs::absolute(m.path).lexically_normal().string()},
          {"scenarios", m.scenarios},
          {"settings", settings},
          {"seeds", m.seeds},
          {"time_limit", m.time_limit},
          {"threads", m.threads},
          {"tasks", m.taskCount()}};
}

Status claimSweepFolder(const std::string& dir, const SweepManifest& m) {
  std::error_code ec;
  fs::create_directories(fs::path(dir) / "tasks", ec);
  if (ec)
    return Error{"--out: cannot create the folder " + dir + ": " + ec.message()};
  const nlohmann::json plan = sweepPlanJson(m);
  const fs::path target = fs::path(dir) / "sweep.json";
  const fs::path mine = fs::path(dir) / (".sweep.json." + processTag());
  if (auto ok = writeFileAtomically(mine.string(), jsonText(plan)); !ok)
    return ok.error();
  // link() fails when the target exists, atomically, also on NFS: exactly one runner's plan
  // becomes sweep.json, and every other one compares against it.
  const bool won = link(mine.c_str(), target.c_str()) == 0;
  const int link_errno = errno;
  fs::remove(mine, ec);
  if (won)
    return Ok{};
  if (link_errno != EEXIST)
    return Error{"cannot write " + target.string() + ": " + std::strerror(link_errno)};
  Result<nlohmann::json> there = readSweepPlan(dir);
  if (!there)
    return there.error();
  if (identity(there.value()) != identity(plan))
    return Error{dir + " holds the results of another sweep (its sweep.json differs in '" +
                 firstDifference(identity(there.value()), identity(plan)) + "', from " +
                 there.value().value("manifest", std::string("?")) +
                 "); give this manifest its own --out folder, or remove " + dir};
  return Ok{};
}

Result<nlohmann::json> readSweepPlan(const std::string& dir) {
  const std::string path = (fs::path(dir) / "sweep.json").string();
  Result<std::string> text = readInputFile(path, "sweep.json", 64u << 20);
  if (!text)
    return Error{text.error().message + " (is " + dir +
                 " a sweep's --out folder? `defvol sweep run` or `sweep task` makes one)"};
  nlohmann::json plan = nlohmann::json::parse(text.value(), nullptr, false);
  if (plan.is_discarded() || !plan.is_object() || plan.value("format", "") != "defvol sweep 1" ||
      !plan.contains("tasks") || !plan["tasks"].is_number_integer() ||
      !plan["scenarios"].is_array() || !plan["settings"].is_array() || !plan["seeds"].is_array())
    return Error{path +
                 ": not a sweep.json defvol wrote (format 'defvol sweep 1' with scenarios, "
                 "settings, seeds and tasks); remove the folder and run the sweep again"};
  return plan;
}

int removeStaleScratch(const std::string& dir) {
  const std::string host = hostName();
  std::error_code ec;
  int removed = 0;
  for (fs::directory_iterator it(fs::path(dir) / "tasks", ec), end; !ec && it != end;
       it.increment(ec)) {
    const pid_t pid = scratchPidOnThisHost(it->path().filename().string(), host);
    if (pid <= 0 || pid == getpid() || processExists(pid))
      continue;
    std::error_code removal;
    if (fs::remove_all(it->path(), removal) > 0 && !removal)
      ++removed;
  }
  return removed;
}

Result<std::string> newTaskScratch(const std::string& dir, long long index) {
  removeStaleScratch(dir);
  const fs::path scratch =
      fs::path(dir) / "tasks" / ("." + std::to_string(index) + "." + processTag());
  std::error_code ec;
  fs::remove_all(scratch, ec);  // a pid reused after a crash on this host
  fs::create_directories(scratch, ec);
  if (ec)
    return Error{"cannot create " + scratch.string() + ": " + ec.message()};
  return scratch.string();
}

Status commitTask(const std::string& dir, long long index, const std::string& scratch) {
  const std::string target = sweepTaskFolder(dir, index);
  std::error_code ec;
  fs::rename(scratch, target, ec);
  if (ec) {
    const std::string why = ec.message();
    const bool beaten = sweepTaskComplete(dir, index);
    fs::remove_all(scratch, ec);
    if (!beaten)
      return Error{"cannot rename " + scratch + " to " + target + ": " + why};
  }
  fs::remove(sweepFailureFile(dir, index), ec);
  return Ok{};
}

void recordTaskFailure(const std::string& dir, long long index, const std::string& reason) {
  // Best effort: the task's exit code already says it failed; this only tells merge why.
  (void)writeFileAtomically(sweepFailureFile(dir, index), reason + "\n");
}

}  // namespace defvol
