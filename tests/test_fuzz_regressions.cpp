// Inputs the fuzzers (tools/fuzz.sh) found trouble with, replayed through the same readers in the
// ordinary build (and under ASan/UBSan in CI): each must give a result or an error, nothing else.
// tests/data/fuzz_regressions/TARGET/ holds them, in the fuzz target's own input format.
#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <iterator>
#include <string>

#include "output/path_file.h"
#include "scenario/scenario_loader.h"
#include "sim/mesh_import.h"

namespace defvol {
namespace {

namespace fs = std::filesystem;

std::string slurp(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  return {std::istreambuf_iterator<char>(in), {}};
}

std::string asFile(const std::string& bytes, const std::string& suffix) {
  const fs::path p =
      fs::temp_directory_path() / ("defvol_regression_" + std::to_string(getpid()) + suffix);
  std::ofstream(p, std::ios::binary) << bytes;
  return p.string();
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
    // The fuzz target's format: the first byte picks the extension.
    const std::string bytes = slurp(f);
    ASSERT_FALSE(bytes.empty()) << f;
    static const char* const kSuffixes[] = {".stl", ".obj", ".dae", ".ply"};
    const std::string path =
        asFile(bytes.substr(1), kSuffixes[static_cast<unsigned char>(bytes[0]) % 4]);
    EXPECT_FALSE(loadMesh(path).ok()) << f << " was refused when found";
    ++replayed;
  }
  for (const fs::path& f : inputs("path_json")) {
    (void)readPathFile(asFile(slurp(f), ".json"));
    ++replayed;
  }
  EXPECT_GE(replayed, 1);
}

}  // namespace
}  // namespace defvol
