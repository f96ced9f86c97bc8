#pragma once
// Scratch folders and whole-file reads shared by the tests that write files.
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <iterator>
#include <string>

namespace defvol::test {

/// An empty folder <temp>/defvol_<suite>_<pid>/<name>, made afresh (the pid keeps two test
/// processes of one suite, e.g. ctest -j, apart).
inline std::filesystem::path scratchDir(const std::string& suite, const std::string& name) {
  const std::filesystem::path dir = std::filesystem::temp_directory_path() /
                                    ("defvol_" + suite + "_" + std::to_string(getpid())) / name;
  std::filesystem::remove_all(dir);
  std::filesystem::create_directories(dir);
  return dir;
}

/// A file's bytes ("" when it cannot be read).
inline std::string slurp(const std::filesystem::path& p) {
  std::ifstream in(p, std::ios::binary);
  return {std::istreambuf_iterator<char>(in), {}};
}

}  // namespace defvol::test
