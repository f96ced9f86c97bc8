// libFuzzer target: the mesh importer (assimp, then our checks) on arbitrary bytes. The first byte
// picks the format by the file's extension (assimp chooses its reader by it), the rest is the file.
#include <cstddef>
#include <cstdint>
#include <string>

#include "fuzz_input_file.h"
#include "sim/mesh_import.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  static const char* const kSuffixes[] = {".stl", ".obj", ".dae", ".ply"};
  if (size < 1)
    return 0;
  const std::string path = defvol::fuzz::asFile(data + 1, size - 1, kSuffixes[data[0] % 4]);
  (void)defvol::loadMesh(path);
  return 0;
}
