// The modules' layering (docs/architecture.md), enforced: every `#include "module/..."` in the
// sources must run downward. The shared include root lets any file include any other, so only a
// test can keep the house's arrows one way.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <iterator>
#include <map>
#include <set>
#include <string>
#include <vector>

namespace {

namespace fs = std::filesystem;

/// Module → the modules (and third-party include prefixes) its files may include.
const std::map<std::string, std::set<std::string>>& allowed() {
  static const std::map<std::string, std::set<std::string>> m = {
      {"core", {"core"}},
      {"geometry", {"geometry", "core"}},
      {"body", {"body", "geometry", "core"}},
      {"solve", {"solve", "body", "geometry", "core"}},
      {"planning", {"planning", "solve", "body", "geometry", "core"}},
      {"render", {"render", "geometry", "core"}},
      {"scenario", {"scenario", "planning", "solve", "body", "geometry", "core"}},
      {"output", {"output", "scenario", "planning", "render", "solve", "body", "geometry", "core"}},
      {"experiments",
       {"experiments", "output", "scenario", "planning", "render", "solve", "body", "geometry",
        "core"}},
      {"app",
       {"app", "experiments", "output", "scenario", "planning", "render", "solve", "body",
        "geometry", "core"}},
      {"tests",
       {"tests", "experiments", "output", "scenario", "planning", "render", "solve", "body",
        "geometry", "core"}},
      {"python",
       {"python", "experiments", "output", "scenario", "planning", "render", "solve", "body",
        "geometry", "core"}},
  };
  return m;
}

/// Third-party headers a module must not see: the physics knows no planner or GL, the body no
/// collision library and no eigensolver, the solvers no collision library (they ask geometry/),
/// the renderer no planner, the planner no GL.
const std::map<std::string, std::vector<std::string>>& forbiddenSystem() {
  static const std::map<std::string, std::vector<std::string>> m = {
      {"core", {"ompl/", "GL/", "Eigen/", "btBullet", "assimp/", "yaml-cpp/", "nlohmann/"}},
      {"geometry", {"ompl/", "GL/", "yaml-cpp/", "nlohmann/", "Spectra/"}},
      {"body",
       {"ompl/", "GL/", "yaml-cpp/", "nlohmann/", "btBullet", "Bullet", "LinearMath/", "assimp/",
        "Spectra/"}},
      {"solve",
       {"ompl/", "GL/", "yaml-cpp/", "nlohmann/", "btBullet", "Bullet", "LinearMath/", "assimp/"}},
      {"planning", {"GL/", "yaml-cpp/", "nlohmann/"}},
      {"render", {"ompl/", "yaml-cpp/"}},
      {"scenario", {"GL/", "nlohmann/"}},
  };
  return m;
}

struct Include {
  std::string file;  ///< relative to the source root
  int line = 0;
  std::string target;
  bool quoted = false;
};

/// The include of one line (`#include "x"` or `#include <x>`, spaces allowed), if it is one.
/// By hand: std::regex draws GCC 12's false maybe-uninitialized warnings under the sanitizers.
bool parseInclude(const std::string& text, std::string& target, bool& quoted) {
  size_t i = text.find_first_not_of(" \t");
  if (i == std::string::npos || text[i] != '#')
    return false;
  i = text.find_first_not_of(" \t", i + 1);
  if (i == std::string::npos || text.compare(i, 7, "include") != 0)
    return false;
  i = text.find_first_not_of(" \t", i + 7);
  if (i == std::string::npos || (text[i] != '"' && text[i] != '<'))
    return false;
  quoted = text[i] == '"';
  const size_t end = text.find(quoted ? '"' : '>', i + 1);
  if (end == std::string::npos)
    return false;
  target = text.substr(i + 1, end - i - 1);
  return true;
}

std::vector<Include> includesOf(const fs::path& root, const fs::path& file) {
  std::vector<Include> out;
  std::ifstream in(file);
  std::string text, target;
  bool quoted = false;
  for (int n = 1; std::getline(in, text); ++n) {
    if (parseInclude(text, target, quoted))
      out.push_back({fs::relative(file, root).string(), n, target, quoted});
  }
  return out;
}

/// "" when the include is allowed, else why not.
std::string violation(const std::string& module, const Include& inc) {
  if (inc.quoted) {
    const size_t slash = inc.target.find('/');
    if (slash == std::string::npos)
      return "";  // a file beside it (generated .inc data)
    const std::string to = inc.target.substr(0, slash);
    if (!allowed().count(to))
      return "";  // not one of ours
    if (!allowed().at(module).count(to))
      return module + "/ may not include " + to + "/";
    return "";
  }
  const auto f = forbiddenSystem().find(module);
  if (f != forbiddenSystem().end())
    for (const std::string& prefix : f->second)
      if (inc.target.rfind(prefix, 0) == 0)
        return module + "/ may not include <" + prefix + "...>";
  return "";
}

std::vector<std::string> violations(const fs::path& root) {
  std::vector<std::string> found;
  for (const auto& [module, _] : allowed()) {
    const fs::path dir = root / module;
    if (!fs::is_directory(dir))
      continue;
    for (const auto& entry : fs::recursive_directory_iterator(dir)) {
      const std::string ext = entry.path().extension().string();
      if (ext != ".h" && ext != ".cpp")
        continue;
      for (const Include& inc : includesOf(root, entry.path()))
        if (std::string why = violation(module, inc); !why.empty())
          found.push_back(inc.file + ":" + std::to_string(inc.line) + ": " + why + " (" +
                          inc.target + ")");
    }
  }
  return found;
}

TEST(Layering, EveryIncludeRunsDownward) {
  const fs::path root(SOURCE_DIR);
  ASSERT_TRUE(fs::is_directory(root / "body")) << root;
  const std::vector<std::string> found = violations(root);
  std::string all;
  for (const std::string& v : found)
    all += "\n  " + v;
  EXPECT_TRUE(found.empty()) << found.size() << " include(s) run the wrong way:" << all;
}

// An include of a module the table does not know is taken for a third party's and not checked:
// every library folder must be in the table.
TEST(Layering, EveryLibraryFolderIsAModuleOfTheTable) {
  const fs::path root(SOURCE_DIR);
  for (const auto& entry : fs::directory_iterator(root)) {
    const fs::path cmake = entry.path() / "CMakeLists.txt";
    if (!entry.is_directory() || !fs::exists(cmake))
      continue;
    std::ifstream in(cmake);
    const std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
    if (text.find("add_library(defvol_") == std::string::npos)
      continue;
    EXPECT_TRUE(allowed().count(entry.path().filename().string()))
        << entry.path().filename() << " builds a library but is not in allowed()";
  }
}

// The checker itself catches what it must (a test that cannot fail checks nothing).
TEST(Layering, TheCheckerRejectsUpwardAndSidewaysIncludes) {
  EXPECT_FALSE(violation("solve", {"solve/a.cpp", 1, "planning/planner.h", true}).empty());
  EXPECT_FALSE(violation("body", {"body/a.cpp", 1, "solve/shape_solver.h", true}).empty());
  EXPECT_FALSE(violation("geometry", {"geometry/a.cpp", 1, "body/lattice.h", true}).empty());
  EXPECT_FALSE(violation("render", {"render/a.cpp", 1, "body/lattice.h", true}).empty());
  EXPECT_FALSE(violation("render", {"render/a.cpp", 1, "solve/shape_checks.h", true}).empty());
  EXPECT_FALSE(violation("body", {"body/a.cpp", 1, "btBulletCollisionCommon.h", false}).empty());
  EXPECT_FALSE(violation("planning", {"planning/a.cpp", 1, "render/image.h", true}).empty());
  EXPECT_FALSE(violation("render", {"render/a.cpp", 1, "planning/planner.h", true}).empty());
  EXPECT_FALSE(violation("output", {"output/a.cpp", 1, "app/commands.h", true}).empty());
  EXPECT_FALSE(violation("output", {"output/a.cpp", 1, "experiments/sweep_merge.h", true}).empty());
  EXPECT_FALSE(
      violation("scenario", {"scenario/a.cpp", 1, "experiments/sweep_manifest.h", true}).empty());
  EXPECT_FALSE(violation("tests", {"tests/a.cpp", 1, "app/commands.h", true}).empty());
  EXPECT_FALSE(violation("python", {"python/src/a.cpp", 1, "app/commands.h", true}).empty());
  EXPECT_FALSE(violation("scenario", {"scenario/a.cpp", 1, "output/path_file.h", true}).empty());
  EXPECT_FALSE(violation("body", {"body/a.cpp", 1, "ompl/base/State.h", false}).empty());
  EXPECT_FALSE(violation("render", {"render/a.cpp", 1, "ompl/base/State.h", false}).empty());
  EXPECT_TRUE(violation("planning", {"planning/a.cpp", 1, "body/lattice.h", true}).empty());
  EXPECT_TRUE(violation("app", {"app/a.cpp", 1, "output/path_file.h", true}).empty());
  EXPECT_TRUE(violation("render", {"render/a.cpp", 1, "glyph_data.inc", true}).empty());
  std::string target;
  bool quoted = false;
  ASSERT_TRUE(parseInclude("  #  include \"planning/planner.h\"  // why", target, quoted));
  EXPECT_EQ(target, "planning/planner.h");
  EXPECT_TRUE(quoted);
  ASSERT_TRUE(parseInclude("#include <ompl/base/State.h>", target, quoted));
  EXPECT_EQ(target, "ompl/base/State.h");
  EXPECT_FALSE(quoted);
  EXPECT_FALSE(parseInclude("// #include \"app/commands.h\"", target, quoted));
}

}  // namespace
