// What a careless user types and must be told off for, end to end through the binary: numbers
// that are not numbers, seeds outside the one rule, and output that cannot be written — help
// included. Each refusal is one line on stderr and exit 2. (Scenario values that are refused —
// bounds whose width overflows, a camera eye out of sight — are files of the broken-scenario
// corpus, tests/data/bad_scenarios, which `Cli.CheckBrokenScenariosExit2...` runs through `check`.)

#include <gtest/gtest.h>

#include <algorithm>
#include <string>

#include "cli_run.h"

namespace {

using defvol::test::CliRun;
using defvol::test::run;

const std::string kGolden = std::string(TEST_DATA_DIR) + "/golden/overlay.png";

void expectRefused(const std::string& args, const std::string& message,
                   const std::string& stdout_to = "") {
  const CliRun r = run(args, stdout_to);
  EXPECT_EQ(r.code, 2) << args << "\n" << r.out;
  EXPECT_EQ(std::count(r.out.begin(), r.out.end(), '\n'), 1) << args << "\n" << r.out;
  EXPECT_EQ(r.out.rfind("defvol: error: ", 0), 0u) << args << "\n" << r.out;
  EXPECT_NE(r.out.find(message), std::string::npos)
      << args << "\n  want: " << message << "\n  got: " << r.out;
}

// CLI11's Range compares with < and >, which NaN passes: `--tolerance nan` compared the images
// and exited 1 as if they differed.
TEST(CliRefusals, CompareRefusesNumbersThatAreNotFinite) {
  const std::string images = "compare " + kGolden + " " + kGolden;
  for (const char* option : {"--tolerance", "--min-psnr"}) {
    for (const char* value : {"nan", "-nan", "inf", "1e999", "x"})
      expectRefused(images + " " + option + " " + value,
                    std::string(option) + ": expected a finite number from 0 to ");
  }
  expectRefused(images + " --tolerance 1.5", "--tolerance: expected a finite number from 0 to 1,");
  const CliRun fine = run(images + " --tolerance 0 --min-psnr 1000");
  EXPECT_EQ(fine.code, 0) << fine.out;
}

// The material, solver and limit options of minimize and bench minimize: no NaN reaches the model
// (bench minimize checks no limits, and took `--strain-limit nan` without a word).
TEST(CliRefusals, PipeOptionsRefuseNumbersThatAreNotFinite) {
  for (const std::string verb : {"minimize", "bench minimize --no-scaling --cases 1"}) {
    for (const char* option :
         {"-E", "--nu", "--zeta", "--tolerance", "--strain-limit", "--curvature-limit"}) {
      for (const char* value : {"nan", "inf"})
        expectRefused(verb + " " + option + " " + value, "expected a finite number, got '");
    }
    expectRefused(verb + " --lambda nan --mu 1e6", "--lambda: expected a finite number");
  }
}

// One rule for every seed (planning/configuration.h, kSeedRule): 1 to 2^62, and the seeds a
// benchmark derives from its first one too.
TEST(CliRefusals, SeedsFollowOneRuleEverywhere) {
  const std::string rule = "a whole number from 1 to 4611686018427387904 (2^62)";
  const std::string scenario = std::string(SCENARIO_DIR) + "/small_post.yaml";
  for (const char* seed : {"-1", "0", "4611686018427387905", "18446744073709551616", "1.5", "x"}) {
    expectRefused(std::string("bench minimize --no-scaling --cases 1 --seed ") + seed, rule);
    expectRefused("plan " + scenario + " --out /nonexistent/never --seed " + seed, rule);
    expectRefused("bench plan " + scenario + " --runs 1 --seed " + seed, rule);
  }
  expectRefused("bench plan " + scenario + " --runs 2 --seed 4611686018427387904",
                "--seed 4611686018427387904 with --runs 2 would use seeds up to "
                "4611686018427387905");
  expectRefused("bench suite --runs 3 --seed 4611686018427387903",
                "would use seeds up to 4611686018427387905");
  const CliRun largest = run("bench minimize --no-scaling --cases 1 --seed 4611686018427387904");
  EXPECT_EQ(largest.code, 0) << largest.out;
}

// Help and the version are output like any other: a full disk gets the system's reason and
// exit 2, not exit 0 having written nothing.
TEST(CliRefusals, HelpThatCannotBeWrittenIsAnError) {
  for (const std::string args : {"--help", "--version", "plan --help", "bench --help",
                                 "bench plan --help", "sweep task --help", "compare --help"}) {
    expectRefused(args, "cannot write to standard output: No space left on device", "/dev/full");
  }
  expectRefused("compare " + kGolden + " " + kGolden, "cannot write to standard output",
                "/dev/full");
}

}  // namespace
