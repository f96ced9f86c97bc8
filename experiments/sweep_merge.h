#pragma once
// `sweep merge`: a sweep folder's task results (output/sweep_folder.h) joined into one OMPL
// benchmark log per scenario — each setting a planner of that experiment, as Planner Arena
// compares them — and a summary per scenario × setting: runs, solved, the success rate with its
// 95 % Wilson interval, time statistics and the median path length. Tasks without a result are
// listed by index, with the reason when the task recorded one; they are never dropped silently.
#include <map>
#include <string>
#include <vector>

#include "core/result.h"
#include "experiments/ompl_log.h"

namespace defvol {

/// One scenario × setting of the sweep.
struct SweepCell {
  std::string scenario;  ///< its name (the scenario file's stem until a task reports it)
  std::string scenario_file;
  std::string setting;
  long long expected = 0;  ///< tasks the manifest has for it
  long long runs = 0;      ///< of them complete
  long long solved = 0;
  double time_limit = 0.0;
  std::vector<double> times;    ///< per complete run; unsolved runs at the time limit or beyond
  std::vector<double> lengths;  ///< per solved run
};

struct SweepMerge {
  std::string name;  ///< the manifest's
  long long tasks = 0;
  std::vector<long long> missing;            ///< indices without a complete result, ascending
  std::map<long long, std::string> reasons;  ///< for those of them that said why
  std::vector<SweepCell> cells;              ///< scenario by scenario, settings in order
  /// The joined logs: file name under DIR/merged ("NAME.log"), log.
  std::vector<std::pair<std::string, OmplLog>> logs;
};

/// Reads DIR/sweep.json and every DIR/tasks/I. An Error for a folder that is not a sweep's; a
/// task result that is damaged or not its index's is listed as missing, with the reason.
Result<SweepMerge> mergeSweep(const std::string& dir);

/// DIR/merged/NAME.log for each scenario with a complete task, summary.txt (the table) and
/// summary.json; earlier merged files are replaced (logs of scenarios without results removed).
Status writeSweepMerge(const std::string& dir, const SweepMerge& merge);

/// Ascending indices as runs, "0-9,12,15-19": the missing tasks in the table, and Slurm's --array.
std::string indexRanges(const std::vector<long long>& indices);

/// The table: one row per scenario × setting, then the missing tasks.
std::string sweepSummaryTable(const SweepMerge& merge);

}  // namespace defvol
