// Determinism against a stored hash, as Box2D's tests pin theirs: small_post's path.json for its
// own seed, one thread. Any change to the model, the solver, the sampler, the local planner,
// smoothing or path.json's format moves it; a restructuring must not.
//
// When the plan changes on purpose, regenerate with
//   build/release/bin/defvol_planning_tests --gtest_filter='PathHash.*'
// which prints the new hash on failure; paste it below and say in the commit why the path changed.
#include <gtest/gtest.h>

#include <cstdint>
#include <cstdio>
#include <string>

#include "output/path_file.h"
#include "scenario/scenario_world.h"
#include "tests/load_scenario_or_abort.h"

namespace defvol {
namespace {

constexpr std::uint64_t kSmallPostPathHash = 0x6bd3cb7d77e6b233;

/// FNV-1a, 64 bits: small, dependency-free and stable across platforms.
std::uint64_t fnv1a(const std::string& bytes) {
  std::uint64_t h = 0xcbf29ce484222325ull;
  for (unsigned char c : bytes) {
    h ^= c;
    h *= 0x100000001b3ull;
  }
  return h;
}

std::string hex(std::uint64_t v) {
  char buf[24];
  std::snprintf(buf, sizeof buf, "0x%016llx", static_cast<unsigned long long>(v));
  return buf;
}

TEST(PathHash, SmallPostPathJsonMatchesTheStoredHash) {
  const Scenario sc = loadOrAbort(std::string(SCENARIO_DIR) + "/small_post.yaml");
  PlannerSettings settings = sc.planner;
  settings.time_limit = 600.0;  // far beyond need, so a sanitizer build reaches the same plan
  settings.threads = 1;
  const PlanResult r = planScenario(sc, settings);
  ASSERT_EQ(r.report.status, PlanStatus::kSolved) << r.report.message;
  nlohmann::json j = pathJson(sc, settings, r);
  j.erase("scenario_file");                    // absolute: it names the checkout, not the plan
  const std::string bytes = j.dump(1) + '\n';  // as writePathFile writes it
  EXPECT_EQ(hex(fnv1a(bytes)), hex(kSmallPostPathHash))
      << "small_post's path.json changed (" << r.path.size() << " states, " << bytes.size()
      << " bytes); if on purpose, store the new hash";
}

}  // namespace
}  // namespace defvol
