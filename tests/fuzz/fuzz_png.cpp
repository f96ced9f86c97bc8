// libFuzzer target: the PNG reader (what `compare` reads) on arbitrary bytes.
#include <cstddef>
#include <cstdint>

#include "fuzz_input_file.h"
#include "render/png_io.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  (void)defvol::render::readPng(defvol::fuzz::asFile(data, size, ".png"));
  return 0;
}
