// libFuzzer target: the sweep manifest reader on arbitrary text. It must return a manifest or an
// error, never crash, hang or trip a sanitizer. The path sits in scenarios/sweeps so that the seed
// corpus's relative scenario paths resolve.
#include <cstddef>
#include <cstdint>
#include <string>

#include "experiments/sweep_manifest.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string text(reinterpret_cast<const char*>(data), size);
  const defvol::Result<defvol::SweepManifest> m =
      defvol::parseSweepManifest(text, std::string(DEFVOL_FUZZ_SWEEP_DIR) + "/fuzzed.yaml");
  if (m) {
    // Every index names a task, and every task's settings apply.
    for (long long i = 0; i < m.value().taskCount() && i < 64; ++i)
      (void)defvol::sweepPlannerSettings(m.value(), defvol::sweepTask(m.value(), i), {});
  }
  return 0;
}
