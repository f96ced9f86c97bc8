#pragma once
// OMPL's benchmark log (one experiment per file) as data: the text that
// ompl::tools::Benchmark::saveResultsToStream writes and ompl_benchmark_statistics.py reads into a
// Planner Arena database, its writer, and a reader for the logs defvol writes — `sweep merge`
// reads each task's one-run log back and joins them.
//
// Kept as text where OMPL keeps text: a run is one value per property, "" where the property has
// no value (an unsolved run's path length), so a log read and written again is the same bytes.
#include <cstdint>
#include <string>
#include <utility>
#include <vector>

#include "core/result.h"

namespace defvol {

struct OmplLogPlanner {
  std::string name;                                         ///< "geometric_QuasiStaticPRM"
  std::vector<std::pair<std::string, std::string>> common;  ///< "key = value" lines, in order
  std::vector<std::string> properties;         ///< "time REAL", "status ENUM", in column order
  std::vector<std::vector<std::string>> runs;  ///< per run, one value per property

  /// The column of the property "PROPERTY TYPE", or -1.
  int column(const std::string& property) const;
};

struct OmplLog {
  std::string version;  ///< "1.5.2"
  std::string experiment;
  std::vector<std::string> experiment_properties;  ///< "name TYPE = value" lines
  std::string host;
  std::string started;        ///< "2026-01-31T12:00:00"
  std::string setup;          ///< the first <<<| |>>> block, lines with their '\n'
  std::string cpu;            ///< the second block
  std::uint64_t seed = 0;     ///< "S is the random seed"
  double time_limit = 0.0;    ///< seconds per run
  double memory_limit = 0.0;  ///< MB per run
  long long runs_per_planner = 0;
  double total_seconds = 0.0;  ///< spent to collect the data
  /// "status|Unknown status|..." lines: the enum's name, then its values' names.
  std::vector<std::vector<std::string>> enums;
  std::vector<OmplLogPlanner> planners;
};

/// The log's text, as OMPL writes it (numbers as C++ streams print them).
std::string omplLogText(const OmplLog& log);

/// Reads a log OMPL's way; an error names `path`, the line and what was expected there. Planner
/// progress data (which defvol never writes) is an error, not skipped.
Result<OmplLog> parseOmplLog(const std::string& text, const std::string& path);

/// parseOmplLog of the file's contents.
Result<OmplLog> readOmplLog(const std::string& path);

}  // namespace defvol
