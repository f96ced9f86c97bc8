// libFuzzer target: the scenario loader on arbitrary text. It must return a scenario or an error,
// never crash, hang or trip a sanitizer. The path sits in tests/data/scenarios so that the seed
// corpus's relative mesh paths resolve.
#include <cstddef>
#include <cstdint>
#include <string>

#include "scenario/scenario_loader.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string text(reinterpret_cast<const char*>(data), size);
  (void)defvol::parseScenario(text, std::string(DEFVOL_FUZZ_SCENARIO_DIR) + "/fuzzed.yaml");
  return 0;
}
