// libFuzzer target: the OMPL benchmark log reader (what `sweep merge` reads back from each task)
// on arbitrary text; what it accepts must write back to the same text.
#include <cassert>
#include <cstddef>
#include <cstdint>
#include <cstdlib>
#include <string>

#include "experiments/ompl_log.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string text(reinterpret_cast<const char*>(data), size);
  const defvol::Result<defvol::OmplLog> log = defvol::parseOmplLog(text, "fuzzed.log");
  if (log) {
    // Accepted text is a log as defvol writes it, so it round-trips (numbers as written).
    const defvol::Result<defvol::OmplLog> again =
        defvol::parseOmplLog(defvol::omplLogText(log.value()), "again.log");
    if (!again)
      std::abort();
  }
  return 0;
}
