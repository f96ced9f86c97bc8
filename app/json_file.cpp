#include "app/json_file.h"

#include <cerrno>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <fstream>

namespace defvol::app {

Status writeJsonFile(const std::string& path, const nlohmann::json& j) {
  return writeTextFile(path, j.dump(1) + '\n');
}

Status writeTextFile(const std::string& path, const std::string& text) {
  namespace fs = std::filesystem;
  const fs::path target(path);
  std::error_code ec;
  if (target.has_parent_path())
    fs::create_directories(target.parent_path(), ec);
  if (ec)
    return Error{"cannot create directory " + target.parent_path().string() + ": " + ec.message()};
  const fs::path tmp = target.string() + ".tmp";
  {
    std::ofstream out(tmp);
    if (!out)
      return Error{"cannot write " + tmp.string() + ": " + std::strerror(errno)};
    out << text;
    if (!out.flush()) {
      out.close();
      fs::remove(tmp, ec);
      return Error{"failed writing " + tmp.string()};
    }
  }
  fs::rename(tmp, target, ec);
  if (ec) {
    fs::remove(tmp, ec);
    return Error{"cannot rename " + tmp.string() + " to " + path + ": " + ec.message()};
  }
  return Ok{};
}

}  // namespace defvol::app
