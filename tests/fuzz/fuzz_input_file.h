#pragma once
// The fuzz targets' inputs as files: the readers under test take paths (as the CLI gives them), so
// each input is written to a file of this process's own in /dev/shm (memory, not disk).
#include <unistd.h>

#include <cstddef>
#include <cstdint>
#include <fstream>
#include <string>

namespace defvol::fuzz {

/// Writes data to this process's scratch file ending in `suffix` and returns its path.
inline std::string asFile(const std::uint8_t* data, std::size_t size, const std::string& suffix) {
  const std::string path = "/dev/shm/defvol_fuzz_" + std::to_string(getpid()) + suffix;
  std::ofstream(path, std::ios::binary | std::ios::trunc)
      .write(reinterpret_cast<const char*>(data), static_cast<std::streamsize>(size));
  return path;
}

/// The mesh target's input format: the first byte picks the file's extension (assimp chooses its
/// reader by it), the rest is the file. Its path, or "" for an empty input.
inline std::string meshAsFile(const std::uint8_t* data, std::size_t size) {
  static const char* const kSuffixes[] = {".stl", ".obj", ".dae", ".ply"};
  if (size < 1)
    return "";
  return asFile(data + 1, size - 1, kSuffixes[data[0] % 4]);
}

}  // namespace defvol::fuzz
