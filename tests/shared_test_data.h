#pragma once
// Test data that takes seconds to make, made once per build tree instead of once per test:
// ctest runs every test in a process of its own (and two at a time under -j2), so a suite's
// SetUpTestSuite runs once per test. The first process to need the data makes it under an
// exclusive lock; the others wait for the lock and read what it made. The data is remade when
// its key — what it was made from, e.g. the binary that made it — changes.
#include <fcntl.h>
#include <sys/file.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <functional>
#include <string>

#include "scratch_files.h"

namespace defvol::test {

/// DIR = TEST_CACHE_DIR/name, made by `make(DIR)` unless DIR holds data of the same key. `make`
/// gets an empty DIR; the key is written after it returns, so an interrupted make is redone.
inline std::filesystem::path sharedTestData(
    const std::string& name, const std::string& key,
    const std::function<void(const std::filesystem::path&)>& make) {
  namespace fs = std::filesystem;
  const fs::path root = fs::path(TEST_CACHE_DIR);
  fs::create_directories(root);
  const fs::path dir = root / name;
  const int lock = open((root / (name + ".lock")).c_str(), O_CREAT | O_RDWR | O_CLOEXEC, 0644);
  if (lock >= 0)
    flock(lock, LOCK_EX);  // released when the descriptor is closed below
  if (slurp(dir / ".key") != key) {
    fs::remove_all(dir);
    fs::create_directories(dir);
    make(dir);
    std::ofstream(dir / ".key", std::ios::binary) << key;
  }
  if (lock >= 0)
    close(lock);
  return dir;
}

/// A key for data a program made: its path, size and modification time (a rebuild changes it).
inline std::string programKey(const std::string& program) {
  namespace fs = std::filesystem;
  std::error_code ec;
  const auto size = fs::file_size(program, ec);
  const auto time = fs::last_write_time(program, ec).time_since_epoch().count();
  return program + " " + std::to_string(size) + " " + std::to_string(time);
}

}  // namespace defvol::test
