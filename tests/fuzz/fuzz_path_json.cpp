// libFuzzer target: the path.json reader (what `render` reads) on arbitrary bytes.
#include <cstddef>
#include <cstdint>

#include "fuzz_input_file.h"
#include "output/path_file.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  (void)defvol::readPathFile(defvol::fuzz::asFile(data, size, ".json"));
  return 0;
}
