// Inputs the fuzzers (tools/fuzz.sh) found trouble with, replayed through the same readers in the
// ordinary build (and under ASan/UBSan in CI): each must give a result or an error, nothing else.
// tests/data/fuzz_regressions/TARGET/ holds them, in the fuzz target's own input format.
#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <iterator>
#include <string>

#include "geometry/mesh_import.h"
#include "output/path_file.h"
#include "scenario/scenario_loader.h"
#include "tests/fuzz/fuzz_input_file.h"

namespace defvol {
namespace {

namespace fs = std::filesystem;

std::string slurp(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  return {std::istreambuf_iterator<char>(in), {}};
}

const std::uint8_t* bytesOf(const std::string& s) {
  return reinterpret_cast<const std::uint8_t*>(s.data());
}

std::vector<fs::path> inputs(const std::string& target) {
  std::vector<fs::path> out;
  const fs::path dir = fs::path(TEST_DATA_DIR) / "fuzz_regressions" / target;
  if (fs::is_directory(dir))
    for (const auto& e : fs::directory_iterator(dir))
      out.push_back(e.path());
  return out;
}

TEST(FuzzRegressions, EveryInputGivesAResultOrAnError) {
  int replayed = 0;
  for (const fs::path& f : inputs("scenario")) {
    (void)parseScenario(slurp(f), f.string());
    ++replayed;
  }
  for (const fs::path& f : inputs("mesh")) {
    const std::string bytes = slurp(f);
    const std::string path = fuzz::meshAsFile(bytesOf(bytes), bytes.size());
    ASSERT_FALSE(path.empty()) << f;
    EXPECT_FALSE(loadMesh(path).ok()) << f << " was refused when found";
    ++replayed;
  }
  for (const fs::path& f : inputs("path_json")) {
    const std::string bytes = slurp(f);
    (void)readPathFile(fuzz::asFile(bytesOf(bytes), bytes.size(), ".json"));
    ++replayed;
  }
  EXPECT_GE(replayed, 1);
}

}  // namespace
}  // namespace defvol
