// OMPL benchmark logs: what benchmarkLog writes reads back into the same structure and the same
// bytes; a damaged log is refused at its line. And the Wilson interval `sweep merge` prints,
// against published values.

#include <gtest/gtest.h>

#include "core/wilson_interval.h"
#include "experiments/benchmark_log.h"
#include "experiments/ompl_log.h"

namespace defvol {
namespace {

/// A scenario and two variants' runs, as bench suite or a sweep task would have them.
std::string twoPlannerLog() {
  Scenario sc;
  sc.name = "probe";
  sc.path = "/x/probe.yaml";
  sc.problem.object.dims = {10, 3, 3};
  BenchmarkVariant a{"QuasiStaticPRM_default", "a", PlannerSettings{}, {}, ""};
  BenchmarkRun solved;
  solved.seed = 7;
  solved.report.status = PlanStatus::kSolved;
  solved.report.seconds = 1.25;
  solved.report.length = 3.5;
  solved.report.max_energy = 0.125;
  solved.report.nodes = 40;
  BenchmarkRun timeout;
  timeout.seed = 8;
  timeout.report.status = PlanStatus::kNoPath;
  timeout.report.seconds = 30.5;
  a.runs = {solved, timeout};
  BenchmarkVariant b{"QuasiStaticPRM_classic", "b", classicSettings(PlannerSettings{}), {}, ""};
  b.runs = {solved};
  return benchmarkLog(sc, {a, b}, 30.0, 33.0, "2026-12-18T05:00:00");
}

TEST(OmplLog, WhatDefvolWritesReadsBackToTheSameBytes) {
  const std::string text = twoPlannerLog();
  const Result<OmplLog> log = parseOmplLog(text, "probe.log");
  ASSERT_TRUE(log.ok()) << log.error().message;
  EXPECT_EQ(omplLogText(log.value()), text);
}

TEST(OmplLog, HoldsTheExperimentItsPlannersAndTheirRuns) {
  const Result<OmplLog> parsed = parseOmplLog(twoPlannerLog(), "probe.log");
  ASSERT_TRUE(parsed.ok()) << parsed.error().message;
  const OmplLog& log = parsed.value();
  EXPECT_EQ(log.experiment, "defvol_probe");
  EXPECT_EQ(log.started, "2026-12-18T05:00:00");
  EXPECT_EQ(log.setup, "scenario /x/probe.yaml\nlattice 10x3x3\n");
  EXPECT_EQ(log.seed, 7u);
  EXPECT_EQ(log.time_limit, 30.0);
  EXPECT_EQ(log.runs_per_planner, 2);
  EXPECT_EQ(log.total_seconds, 33.0);
  ASSERT_EQ(log.enums.size(), 1u);
  EXPECT_EQ(log.enums[0].front(), "status");
  EXPECT_EQ(log.enums[0][7], "Exact solution");  // PlannerStatus::EXACT_SOLUTION is 6
  ASSERT_EQ(log.planners.size(), 2u);
  const OmplLogPlanner& a = log.planners[0];
  EXPECT_EQ(a.name, "geometric_QuasiStaticPRM_default");
  ASSERT_EQ(a.runs.size(), 2u);
  const int time = a.column("time"), solved = a.column("solved"), length = a.column("path_length");
  ASSERT_GE(time, 0);
  ASSERT_GE(solved, 0);
  ASSERT_GE(length, 0);
  EXPECT_EQ(a.runs[0][static_cast<size_t>(time)], "1.25");
  EXPECT_EQ(a.runs[0][static_cast<size_t>(length)], "3.5");
  EXPECT_EQ(a.runs[1][static_cast<size_t>(solved)], "0");
  EXPECT_EQ(a.runs[1][static_cast<size_t>(length)], "");  // no path, no length: NULL in the db
  EXPECT_EQ(a.runs[1][static_cast<size_t>(time)], "30.5");
  EXPECT_EQ(a.column("tim"), -1);
  EXPECT_EQ(log.planners[1].name, "geometric_QuasiStaticPRM_classic");
  EXPECT_EQ(log.planners[1].runs.size(), 1u);
}

/// The log with its line `n` (1-based) replaced.
std::string withLine(const std::string& text, int n, const std::string& line) {
  size_t begin = 0;
  for (int k = 1; k < n; ++k)
    begin = text.find('\n', begin) + 1;
  const size_t end = text.find('\n', begin);
  return text.substr(0, begin) + line + text.substr(end);
}

TEST(OmplLog, ADamagedLogIsRefusedAtItsLine) {
  const std::string text = twoPlannerLog();
  struct Case {
    int line;
    std::string replacement, message;
  };
  const std::vector<Case> cases = {
      {1, "OMPL versio 1.5.2", "probe.log:1: got 'OMPL versio 1.5.2'"},
      {3, "x experiment properties", "probe.log:3: got 'x experiment properties'"},
      {14, "abc seconds per run", "probe.log:14: got 'abc seconds per run'"},
      {14, "nan seconds per run", "probe.log:14:"},
      {21, "2 planners", "planner"},  // the planner count stays but the line moves: caught later
  };
  for (const Case& c : cases) {
    const Result<OmplLog> r = parseOmplLog(withLine(text, c.line, c.replacement), "probe.log");
    ASSERT_FALSE(r.ok()) << c.replacement;
    EXPECT_NE(r.error().message.find(c.message), std::string::npos) << r.error().message;
  }
  const Result<OmplLog> cut = parseOmplLog(text.substr(0, text.size() / 2), "probe.log");
  ASSERT_FALSE(cut.ok());
  EXPECT_NE(cut.error().message.find("probe.log:"), std::string::npos);
  const Result<OmplLog> extra = parseOmplLog(text + "junk\n", "probe.log");
  ASSERT_FALSE(extra.ok());
  EXPECT_NE(extra.error().message.find("after the last planner"), std::string::npos);
  const size_t run = text.find("; 1; 6; 1.25; \n");
  ASSERT_NE(run, std::string::npos);
  const Result<OmplLog> fewer =
      parseOmplLog(text.substr(0, run) + "; 1; 1.25; \n" + text.substr(run + 15), "probe.log");
  ASSERT_FALSE(fewer.ok());
  EXPECT_NE(fewer.error().message.find("values"), std::string::npos) << fewer.error().message;
}

// Newcombe, "Two-sided confidence intervals for the single proportion: comparison of seven
// methods", Statistics in Medicine 17 (1998): its worked examples for method 3 (the score
// interval without continuity correction), to the four decimals printed there.
TEST(WilsonInterval, MatchesNewcombesTable) {
  struct Case {
    long long r, n;
    double lo, hi;
  };
  for (const Case& c : {Case{81, 263, 0.2553, 0.3662}, Case{15, 148, 0.0624, 0.1605},
                        Case{0, 20, 0.0000, 0.1611}, Case{1, 29, 0.0061, 0.1718}}) {
    const RateInterval ci = wilsonInterval(c.r, c.n);
    EXPECT_NEAR(ci.lo, c.lo, 5e-5) << c.r << "/" << c.n;
    EXPECT_NEAR(ci.hi, c.hi, 5e-5) << c.r << "/" << c.n;
  }
}

TEST(WilsonInterval, StaysInsideTheUnitIntervalAndIsSymmetric) {
  for (long long n : {1, 2, 20, 1000}) {
    for (long long r = 0; r <= n; ++r) {
      const RateInterval ci = wilsonInterval(r, n);
      const RateInterval mirror = wilsonInterval(n - r, n);
      EXPECT_GE(ci.lo, 0.0);
      EXPECT_LE(ci.hi, 1.0);
      EXPECT_LT(ci.lo, ci.hi);
      const double p = static_cast<double>(r) / static_cast<double>(n);
      EXPECT_LE(ci.lo, p);
      EXPECT_GE(ci.hi, p);
      EXPECT_NEAR(ci.lo, 1.0 - mirror.hi, 1e-12);
    }
  }
  EXPECT_EQ(wilsonInterval(20, 20).hi, 1.0);
  EXPECT_EQ(wilsonInterval(0, 20).lo, 0.0);
  // 20 of 20 still allows a true rate of 83.9 %: why the summary prints the interval.
  EXPECT_NEAR(wilsonInterval(20, 20).lo, 0.8389, 5e-5);
}

}  // namespace
}  // namespace defvol
