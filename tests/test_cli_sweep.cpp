// `defvol sweep` end to end: the tasks a manifest expands into, the same paths whether they run
// one or two at a time, resuming, missing and failed tasks in the merge, indices from Slurm and
// Kubernetes, a task stopped by SIGTERM, and the Slurm and Kubernetes files (a stand-in sbatch
// records what would be submitted; tests/slurm/ submits to a real one-node Slurm).

#include <gtest/gtest.h>
#include <sys/stat.h>
#include <sys/wait.h>
#include <yaml-cpp/yaml.h>

#include <csignal>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>

#include "cli_run.h"
#include "core/host_name.h"
#include "experiments/ompl_log.h"
#include "scratch_files.h"
#include "shared_test_data.h"

namespace defvol {
namespace {

namespace fs = std::filesystem;
using test::CliRun;
using test::run;
using test::slurp;

fs::path scratch(const std::string& name) {
  return test::scratchDir("cli_sweep", name);
}

/// 2 scenarios x 2 seeds: small_post and cable_frame, each plan a second or two on one thread.
std::string manifestText(const std::string& extra = "") {
  return "name: pair\nscenarios:\n  - " + std::string(SCENARIO_DIR) + "/small_post.yaml\n  - " +
         SCENARIO_DIR + "/cable_frame.yaml\nseeds: [3, 4]\ntime_limit: 60\n" + extra;
}

fs::path writeManifest(const fs::path& dir, const std::string& extra = "") {
  const fs::path m = dir / "sweep.yaml";
  std::ofstream(m) << manifestText(extra);
  return m;
}

/// One sweep, run once per build tree for the tests that read its results (tests/
/// shared_test_data.h): each test copies it before changing it, and writes only its own scratch.
class SweepRun : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    const std::string key = test::programKey(DEFVOL_BINARY) + "\n" + manifestText();
    root_ = new fs::path(test::sharedTestData("cli_sweep_pair", key, [](const fs::path& dir) {
      const fs::path manifest = writeManifest(dir);
      const CliRun r =
          run("sweep run " + manifest.string() + " --out " + (dir / "one").string() + " --jobs 1");
      std::ofstream(dir / "run_code.txt") << r.code;
      std::ofstream(dir / "run_output.txt", std::ios::binary) << r.out;
    }));
    manifest_ = new fs::path(*root_ / "sweep.yaml");
    one_ = new CliRun();
    one_->code = std::stoi("0" + slurp(*root_ / "run_code.txt"));
    one_->out = slurp(*root_ / "run_output.txt");
  }
  static void TearDownTestSuite() {
    delete one_;
    delete manifest_;
    delete root_;
  }
  /// A copy of the --jobs 1 sweep's folder to change.
  static fs::path copyOfOne(const std::string& name) {
    const fs::path to = scratch(name);
    fs::remove_all(to);
    fs::copy(*root_ / "one", to, fs::copy_options::recursive);
    return to;
  }
  static fs::path* root_;
  static fs::path* manifest_;
  static CliRun* one_;
};
fs::path* SweepRun::root_ = nullptr;
fs::path* SweepRun::manifest_ = nullptr;
CliRun* SweepRun::one_ = nullptr;

TEST_F(SweepRun, RunsEveryTaskAndMergesThem) {
  ASSERT_EQ(one_->code, 0) << one_->out;
  EXPECT_NE(one_->out.find("all 4 tasks complete"), std::string::npos) << one_->out;
  for (int i = 0; i < 4; ++i) {
    const fs::path task = *root_ / "one" / "tasks" / std::to_string(i);
    for (const char* file : {"task.json", "report.json", "run.log", "path.json"})
      EXPECT_TRUE(fs::exists(task / file)) << task / file;
  }
  const nlohmann::json summary = nlohmann::json::parse(slurp(*root_ / "one/merged/summary.json"));
  EXPECT_EQ(summary["tasks"], 4);
  EXPECT_EQ(summary["complete"], 4);
  ASSERT_EQ(summary["cells"].size(), 2u);
  EXPECT_EQ(summary["cells"][0]["scenario"], "small_post");
  EXPECT_EQ(summary["cells"][1]["scenario"], "cable_frame");
  EXPECT_EQ(summary["cells"][1]["runs"], 2);
  EXPECT_EQ(summary["cells"][1]["solved"], 2);
  EXPECT_NEAR(summary["cells"][1]["success_rate_95"][0].get<double>(), 0.3424, 5e-5);  // 2/2
}

// The same tasks in one process or two at a time: the same paths, byte for byte.
TEST_F(SweepRun, OneOrTwoAtATimeGiveTheSamePaths) {
  const fs::path two_dir = scratch("two");
  const CliRun two =
      run("sweep run " + manifest_->string() + " --out " + two_dir.string() + " --jobs 2");
  ASSERT_EQ(two.code, 0) << two.out;
  for (int i = 0; i < 4; ++i) {
    const std::string task = "tasks/" + std::to_string(i) + "/path.json";
    const std::string a = slurp(*root_ / "one" / task), b = slurp(two_dir / task);
    EXPECT_FALSE(a.empty()) << task;
    EXPECT_EQ(a, b) << task;
  }
}

// Each scenario's log holds its runs in seed order under one planner; OMPL's format read back.
TEST_F(SweepRun, MergedLogsHoldEveryRunOfTheirScenario) {
  for (const char* name : {"small_post", "cable_frame"}) {
    const std::string file = (*root_ / "one/merged" / (std::string(name) + ".log")).string();
    const Result<OmplLog> log = readOmplLog(file);
    ASSERT_TRUE(log.ok()) << log.error().message;
    EXPECT_EQ(log.value().experiment, std::string("defvol_") + name);
    ASSERT_EQ(log.value().planners.size(), 1u);
    const OmplLogPlanner& p = log.value().planners[0];
    EXPECT_EQ(p.name, "geometric_QuasiStaticPRM_default");
    ASSERT_EQ(p.runs.size(), 2u);
    const auto seed = static_cast<size_t>(p.column("seed"));
    EXPECT_EQ(p.runs[0][seed], "3");
    EXPECT_EQ(p.runs[1][seed], "4");
    EXPECT_EQ(log.value().runs_per_planner, 2);
    EXPECT_EQ(log.value().time_limit, 60.0);
  }
}

// A lost task is listed, a resubmission runs it and only it, and the merge is whole again.
TEST_F(SweepRun, AMissingTaskIsListedAndAResumeRunsOnlyIt) {
  const fs::path dir = copyOfOne("resume");
  fs::remove_all(dir / "tasks/2");
  const CliRun merged = run("sweep merge " + dir.string());
  EXPECT_EQ(merged.code, 1) << merged.out;
  EXPECT_NE(merged.out.find("1 of 4 tasks have no result: 2"), std::string::npos) << merged.out;
  EXPECT_NE(merged.out.find("1/2"), std::string::npos) << merged.out;  // cable_frame's runs
  const auto before = fs::last_write_time(dir / "tasks/1/task.json");
  const CliRun resumed = run("sweep run " + manifest_->string() + " --out " + dir.string());
  ASSERT_EQ(resumed.code, 0) << resumed.out;
  EXPECT_NE(resumed.out.find("3 complete already; running 1"), std::string::npos) << resumed.out;
  EXPECT_EQ(fs::last_write_time(dir / "tasks/1/task.json"), before);
  EXPECT_EQ(slurp(dir / "tasks/2/path.json"), slurp(*root_ / "one/tasks/2/path.json"));
  const CliRun again =
      run("sweep task " + manifest_->string() + " --index 2 --out " + dir.string());
  EXPECT_EQ(again.code, 0);
  EXPECT_NE(again.out.find("already complete"), std::string::npos) << again.out;
}

// A result damaged after the fact (a truncated log, a task.json of another task) is listed with
// what to do, and the rest still merges.
TEST_F(SweepRun, ADamagedResultIsListedWithWhatToDo) {
  const fs::path dir = copyOfOne("damaged");
  const std::string log = slurp(dir / "tasks/1/run.log");
  std::ofstream(dir / "tasks/1/run.log") << log.substr(0, log.size() / 2);
  fs::copy_file(dir / "tasks/0/task.json", dir / "tasks/3/task.json",
                fs::copy_options::overwrite_existing);
  const CliRun r = run("sweep merge " + dir.string());
  EXPECT_EQ(r.code, 1) << r.out;
  EXPECT_NE(r.out.find("2 of 4 tasks have no result: 1,3"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("task 1: " + (dir / "tasks/1/run.log").string() + ":"), std::string::npos)
      << r.out;
  EXPECT_NE(r.out.find("not the result of task 3"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("remove " + (dir / "tasks/3").string()), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("small_post  default       1/2"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("cable_frame default       1/2"), std::string::npos) << r.out;
}

TEST_F(SweepRun, ListShowsEachTasksResult) {
  const fs::path dir = copyOfOne("listed");
  fs::remove_all(dir / "tasks/0");
  const CliRun r = run("sweep list " + manifest_->string() + " --out " + dir.string());
  ASSERT_EQ(r.code, 0) << r.out;
  EXPECT_NE(r.out.find("small_post   default       3  -"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("cable_frame  default       4  solved"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("4 tasks"), std::string::npos);
}

// Slurm gives SLURM_ARRAY_TASK_ID (plus the array's offset), Kubernetes JOB_COMPLETION_INDEX.
TEST_F(SweepRun, TheIndexComesFromTheSchedulerWhenNotGiven) {
  const std::string task =
      "sweep task " + manifest_->string() + " --out " + (*root_ / "one").string();
  const CliRun slurm = run(task + " --index-offset 2", "", "SLURM_ARRAY_TASK_ID=1 ");
  EXPECT_EQ(slurm.code, 0) << slurm.out;
  EXPECT_NE(slurm.out.find("task 3 of 4: already complete"), std::string::npos) << slurm.out;
  const CliRun k8s = run(task, "", "JOB_COMPLETION_INDEX=0 ");
  EXPECT_NE(k8s.out.find("task 0 of 4: already complete"), std::string::npos) << k8s.out;
  const CliRun none = run(task, "", "env -u SLURM_ARRAY_TASK_ID -u JOB_COMPLETION_INDEX ");
  EXPECT_EQ(none.code, 2);
  EXPECT_NE(none.out.find("no task index"), std::string::npos) << none.out;
  const CliRun beyond = run(task, "", "SLURM_ARRAY_TASK_ID=4 ");
  EXPECT_EQ(beyond.code, 2);
  EXPECT_NE(beyond.out.find("SLURM_ARRAY_TASK_ID is 4, but the sweep has tasks 0 to 3"),
            std::string::npos)
      << beyond.out;
  const CliRun garbage = run(task, "", "SLURM_ARRAY_TASK_ID=x1 ");
  EXPECT_EQ(garbage.code, 2);
  EXPECT_NE(garbage.out.find("SLURM_ARRAY_TASK_ID is 'x1'"), std::string::npos) << garbage.out;
}

// Results of two manifests never mix in one folder.
TEST_F(SweepRun, AFolderOfAnotherSweepIsRefused) {
  const fs::path other = writeManifest(scratch("other_manifest"), "threads: 2\n");
  const CliRun r =
      run("sweep task " + other.string() + " --index 0 --out " + (*root_ / "one").string());
  EXPECT_EQ(r.code, 2);
  EXPECT_NE(r.out.find("holds the results of another sweep"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("'threads'"), std::string::npos) << r.out;
}

// Resubmitting asks Slurm for the pending tasks only; --dry-run writes the scripts and says what
// it would submit.
TEST_F(SweepRun, SlurmDryRunWritesTheScriptsAndArraysOnlyThePendingTasks) {
  const fs::path dir = copyOfOne("dry_run");
  fs::remove_all(dir / "tasks/1");
  fs::remove_all(dir / "tasks/2");
  const CliRun r = run("sweep slurm " + manifest_->string() + " --out " + dir.string() +
                           " --max-parallel 3 --partition debug --dry-run",
                       "", "PATH=/usr/bin:/bin ");
  ASSERT_EQ(r.code, 0) << r.out;
  EXPECT_NE(r.out.find("'--array=1-2%3'"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("'--dependency=afterok:JOBS'"), std::string::npos) << r.out;
  const std::string script = slurp(dir / "slurm/task.sbatch");
  EXPECT_NE(script.find("#SBATCH --partition=debug\n"), std::string::npos) << script;
  EXPECT_NE(script.find("#SBATCH --cpus-per-task=1\n"), std::string::npos);
  EXPECT_NE(script.find("#SBATCH --time=7\n"), std::string::npos);  // 1.5 x 60 s + 5 min
  EXPECT_NE(script.find("#SBATCH --output=" + dir.string() + "/logs/slurm-%A_%a.out"),
            std::string::npos);
  EXPECT_NE(script.find("sweep task '" + manifest_->string() + "' --out '" + dir.string()),
            std::string::npos)
      << script;
  EXPECT_EQ(std::system(("bash -n " + (dir / "slurm/task.sbatch").string()).c_str()), 0);
  EXPECT_EQ(std::system(("bash -n " + (dir / "slurm/merge.sbatch").string()).c_str()), 0);

  // Three tasks per array task: tasks 1 and 2 are both in array task 0 (tasks 0-2).
  const CliRun chunked = run("sweep slurm " + manifest_->string() + " --out " + dir.string() +
                                 " --tasks-per-job 3 --dry-run",
                             "", "PATH=/usr/bin:/bin ");
  ASSERT_EQ(chunked.code, 0) << chunked.out;
  EXPECT_NE(chunked.out.find("'--array=0' '" + (dir / "slurm/task.sbatch").string() + "' '0'"),
            std::string::npos)
      << chunked.out;
  const std::string loop = slurp(dir / "slurm/task.sbatch");
  EXPECT_NE(loop.find("first=$(( ${1:-0} + SLURM_ARRAY_TASK_ID * 3 ))"), std::string::npos) << loop;
  EXPECT_NE(loop.find("i < first + 3 && i < 4"), std::string::npos) << loop;
  EXPECT_NE(loop.find("#SBATCH --time=21\n"), std::string::npos) << loop;
  EXPECT_EQ(std::system(("bash -n " + (dir / "slurm/task.sbatch").string()).c_str()), 0);
}

// The chunked script run by hand as Slurm would: array task 1 of 3 per job is tasks 3 (and 4, 5,
// which the sweep does not have).
TEST_F(SweepRun, AnArrayTaskOfSeveralSweepTasksRunsItsOwn) {
  const fs::path dir = copyOfOne("chunk");
  fs::remove_all(dir / "tasks/2");
  fs::remove_all(dir / "tasks/3");
  ASSERT_EQ(run("sweep slurm " + manifest_->string() + " --out " + dir.string() +
                " --tasks-per-job 3 --dry-run")
                .code,
            0);
  const int status =
      std::system(("SLURM_ARRAY_TASK_ID=1 bash " + (dir / "slurm/task.sbatch").string() + " 0 > " +
                   (dir / "chunk.out").string() + " 2>&1")
                      .c_str());
  EXPECT_EQ(status, 0) << slurp(dir / "chunk.out");
  EXPECT_TRUE(fs::exists(dir / "tasks/3/path.json"));
  EXPECT_FALSE(fs::exists(dir / "tasks/2"));  // array task 0's
}

/// A stand-in sbatch on PATH: it appends its arguments to calls.txt and prints job ids 100, 101.
fs::path fakeSbatch(const fs::path& dir) {
  const fs::path bin = dir / "bin";
  fs::create_directories(bin);
  std::ofstream(bin / "sbatch") << "#!/bin/sh\necho \"$@\" >> " << (dir / "calls.txt").string()
                                << "\nn=$(wc -l < " << (dir / "calls.txt").string()
                                << ")\necho $((99 + n))\n";
  fs::permissions(bin / "sbatch", fs::perms::owner_all);
  return bin;
}

TEST_F(SweepRun, SlurmSubmitsTheArrayThenAMergeAfterIt) {
  const fs::path dir = scratch("submit");
  const fs::path bin = fakeSbatch(dir);
  const CliRun r = run("sweep slurm " + manifest_->string() + " --out " + (dir / "out").string() +
                           " --max-parallel 2",
                       "", "PATH=" + bin.string() + ":/usr/bin:/bin ");
  ASSERT_EQ(r.code, 0) << r.out;
  EXPECT_NE(r.out.find("submitted array job 100"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("submitted merge job 101"), std::string::npos) << r.out;
  const std::string calls = slurp(dir / "calls.txt");
  EXPECT_NE(
      calls.find("--parsable --array=0-3%2 " + (dir / "out/slurm/task.sbatch").string() + " 0\n"),
      std::string::npos)
      << calls;
  EXPECT_NE(calls.find("--parsable --kill-on-invalid-dep=yes --dependency=afterok:100 " +
                       (dir / "out/slurm/merge.sbatch").string() + "\n"),
            std::string::npos)
      << calls;
}

TEST_F(SweepRun, ASlurmThatRefusesIsReported) {
  const fs::path dir = scratch("refused");
  fs::create_directories(dir / "bin");
  std::ofstream(dir / "bin/sbatch") << "#!/bin/sh\necho 'sbatch: error: invalid partition' >&2\n"
                                       "exit 1\n";
  fs::permissions(dir / "bin/sbatch", fs::perms::owner_all);
  const CliRun r = run("sweep slurm " + manifest_->string() + " --out " + (dir / "out").string(),
                       "", "PATH=" + (dir / "bin").string() + ":/usr/bin:/bin ");
  EXPECT_EQ(r.code, 2);
  EXPECT_NE(r.out.find("sbatch failed (exit 1): sbatch: error: invalid partition"),
            std::string::npos)
      << r.out;
}

TEST_F(SweepRun, K8sWritesAnIndexedJobOnTheClaim) {
  const fs::path dir = scratch("k8s");
  const CliRun r =
      run("sweep k8s " + manifest_->string() + " --out " + (dir / "out").string() +
          " --image registry.example/defvol:1 --claim sweeps --mount-path / --parallelism 3");
  ASSERT_EQ(r.code, 0) << r.out;
  const YAML::Node job = YAML::LoadFile((dir / "out/k8s/job.yaml").string());
  EXPECT_EQ(job["apiVersion"].as<std::string>(), "batch/v1");
  EXPECT_EQ(job["kind"].as<std::string>(), "Job");
  EXPECT_EQ(job["metadata"]["name"].as<std::string>(), "defvol-pair");
  EXPECT_EQ(job["spec"]["completionMode"].as<std::string>(), "Indexed");
  EXPECT_EQ(job["spec"]["completions"].as<int>(), 4);
  EXPECT_EQ(job["spec"]["parallelism"].as<int>(), 3);
  const YAML::Node pod = job["spec"]["template"]["spec"];
  EXPECT_EQ(pod["restartPolicy"].as<std::string>(), "Never");
  const YAML::Node container = pod["containers"][0];
  EXPECT_EQ(container["image"].as<std::string>(), "registry.example/defvol:1");
  const auto command = container["command"].as<std::vector<std::string>>();
  const std::vector<std::string> head = {
      "defvol", "sweep", "task", manifest_->string(), "--out", (dir / "out").string()};
  ASSERT_GE(command.size(), head.size());
  EXPECT_TRUE(std::equal(head.begin(), head.end(), command.begin()));
  EXPECT_EQ(pod["volumes"][0]["persistentVolumeClaim"]["claimName"].as<std::string>(), "sweeps");
  EXPECT_EQ(container["volumeMounts"][0]["mountPath"].as<std::string>(), "/");

  const CliRun outside =
      run("sweep k8s " + manifest_->string() + " --out " + (dir / "out").string() +
          " --image i --claim c --mount-path /nonexistent/mount");
  EXPECT_EQ(outside.code, 2);
  EXPECT_NE(outside.out.find("is not under --mount-path /nonexistent/mount"), std::string::npos)
      << outside.out;
}

// A task whose scenario does not load exits 1 and says why in failed/I.txt; merge repeats it.
TEST(CliSweep, ATaskThatCannotRunSaysWhyAndMergeListsIt) {
  const fs::path dir = scratch("broken_scenario");
  const fs::path manifest = dir / "sweep.yaml";
  std::ofstream(manifest) << "scenarios: [" << TEST_DATA_DIR
                          << "/bad_scenarios/algorithm_unknown.yaml]\nseeds: {count: 1}\n";
  const CliRun listed = run("sweep list " + manifest.string());
  EXPECT_EQ(listed.code, 2);
  EXPECT_NE(listed.out.find(manifest.string() + ":1:13: scenarios[0]: the scenario does not load:"),
            std::string::npos)
      << listed.out;
  EXPECT_NE(listed.out.find("algorithm_unknown.yaml:29:14"), std::string::npos) << listed.out;

  const CliRun task =
      run("sweep task " + manifest.string() + " --index 0 --out " + (dir / "out").string());
  EXPECT_EQ(task.code, 1) << task.out;
  EXPECT_FALSE(fs::exists(dir / "out/tasks/0"));
  EXPECT_NE(slurp(dir / "out/failed/0.txt").find("unknown planner algorithm"), std::string::npos);
  const CliRun merged = run("sweep merge " + (dir / "out").string());
  EXPECT_EQ(merged.code, 1);
  EXPECT_NE(merged.out.find("1 of 1 tasks have no result: 0"), std::string::npos) << merged.out;
  EXPECT_NE(merged.out.find("task 0: could not run: " + std::string(TEST_DATA_DIR) +
                            "/bad_scenarios/algorithm_unknown.yaml:29:14"),
            std::string::npos)
      << merged.out;
}

TEST(CliSweep, BadManifestsAndFoldersAreRefusedWithTheirLocation) {
  const std::string bad = std::string(TEST_DATA_DIR) + "/bad_sweeps/scenario_missing.yaml";
  const CliRun r = run("sweep list " + bad);
  EXPECT_EQ(r.code, 2);
  EXPECT_NE(r.out.find(bad + ":4:5: scenarios[1]: no scenario file"), std::string::npos) << r.out;
  const CliRun merge = run("sweep merge " + scratch("not_a_sweep").string());
  EXPECT_EQ(merge.code, 2);
  EXPECT_NE(merge.out.find("sweep.json"), std::string::npos) << merge.out;
  EXPECT_NE(merge.out.find("is " + scratch("not_a_sweep").string() + " a sweep's --out folder?"),
            std::string::npos)
      << merge.out;
}

// scancel sends SIGTERM: the planner stops, and nothing of the task is kept — not even its
// scratch folder — so the merge lists it and a resubmission runs it whole.
TEST(CliSweep, ATaskStoppedBySigtermKeepsNothing) {
  const fs::path dir = scratch("sigterm");
  const fs::path manifest = dir / "sweep.yaml";
  std::ofstream(manifest) << "scenarios: [" << TEST_DATA_DIR
                          << "/scenarios/sealed_goal.yaml]\nseeds: {count: 1}\ntime_limit: 600\n";
  const fs::path out = dir / "out";
  const pid_t pid =
      test::spawn({"sweep", "task", manifest.string(), "--index", "0", "--out", out.string()},
                  (dir / "task.out").string());
  ASSERT_GT(pid, 0);
  bool started = false;
  for (int i = 0; i < 500 && !started; ++i) {
    usleep(10000);
    started = slurp(dir / "task.out").find("task 0 of 1: ") != std::string::npos;
  }
  ASSERT_TRUE(started) << slurp(dir / "task.out");
  usleep(300000);
  kill(pid, SIGTERM);
  int status = 0;
  ASSERT_EQ(waitpid(pid, &status, 0), pid);
  ASSERT_TRUE(WIFEXITED(status)) << "killed instead of stopping";
  EXPECT_EQ(WEXITSTATUS(status), 1);
  EXPECT_NE(slurp(dir / "task.out").find("interrupted"), std::string::npos)
      << slurp(dir / "task.out");
  EXPECT_FALSE(fs::exists(out / "tasks/0"));
  EXPECT_FALSE(fs::exists(out / "failed/0.txt"));  // stopped, not failed
  size_t left = 0;
  for ([[maybe_unused]] const auto& e : fs::directory_iterator(out / "tasks"))
    ++left;
  EXPECT_EQ(left, 0u) << "scratch folders left behind";
}

// SIGKILL (the OOM killer, a node's reboot) gives a task no chance to clean up: its scratch folder
// stays. The next task started on the same host removes it once its process is gone, and leaves
// a live process's scratch and another host's alone.
TEST(CliSweep, AScratchFolderLeftBySigkillIsRemovedByTheNextTaskOnThisHost) {
  const fs::path dir = scratch("sigkill");
  const fs::path manifest = dir / "sweep.yaml";
  std::ofstream(manifest) << "scenarios: [" << TEST_DATA_DIR << "/scenarios/sealed_goal.yaml, "
                          << SCENARIO_DIR << "/small_post.yaml]\nseeds: {count: 1}\n"
                          << "time_limit: 600\n";
  const fs::path out = dir / "out";
  const pid_t pid =
      test::spawn({"sweep", "task", manifest.string(), "--index", "0", "--out", out.string()},
                  (dir / "task.out").string());
  ASSERT_GT(pid, 0);
  const fs::path killed = out / "tasks" / (".0." + hostName() + "." + std::to_string(pid));
  for (int i = 0; i < 1000 && !fs::exists(killed); ++i)
    usleep(10000);
  ASSERT_TRUE(fs::exists(killed)) << slurp(dir / "task.out");
  kill(pid, SIGKILL);
  ASSERT_EQ(waitpid(pid, nullptr, 0), pid);
  ASSERT_TRUE(fs::exists(killed));
  const fs::path live = out / "tasks" / (".0." + hostName() + "." + std::to_string(getpid()));
  const fs::path elsewhere = out / "tasks" / (".0.another-host." + std::to_string(pid));
  fs::create_directories(live);
  fs::create_directories(elsewhere);

  const CliRun next = run("sweep task " + manifest.string() + " --index 1 --out " + out.string());
  ASSERT_EQ(next.code, 0) << next.out;
  EXPECT_FALSE(fs::exists(killed)) << "the killed task's scratch folder stayed";
  EXPECT_TRUE(fs::exists(live)) << "a running process's scratch folder was removed";
  EXPECT_TRUE(fs::exists(elsewhere)) << "another host's scratch folder was removed";
  EXPECT_TRUE(fs::exists(out / "tasks/1/task.json"));
}

}  // namespace
}  // namespace defvol
