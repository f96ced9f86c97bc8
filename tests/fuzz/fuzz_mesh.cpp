// libFuzzer target: the mesh importer (assimp, then our checks) on arbitrary bytes, in
// meshAsFile's format.
#include <cstddef>
#include <cstdint>
#include <string>

#include "fuzz_input_file.h"
#include "geometry/mesh_import.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  if (const std::string path = defvol::fuzz::meshAsFile(data, size); !path.empty())
    (void)defvol::loadMesh(path);
  return 0;
}
