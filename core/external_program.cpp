#include "core/external_program.h"

#include <cstdlib>
#include <filesystem>
#include <system_error>

namespace defvol {

namespace fs = std::filesystem;

std::string findOnPath(const std::string& name) {
  const char* path = std::getenv("PATH");
  if (!path)
    return "";
  std::string dirs = path;
  size_t at = 0;
  while (at <= dirs.size()) {
    const size_t end = std::min(dirs.find(':', at), dirs.size());
    const fs::path candidate = fs::path(dirs.substr(at, end - at)) / name;
    std::error_code ec;
    if (end > at && fs::is_regular_file(candidate, ec) &&
        (fs::status(candidate, ec).permissions() & fs::perms::owner_exec) != fs::perms::none)
      return candidate.string();
    at = end + 1;
  }
  return "";
}

std::string shellQuote(const std::string& s) {
  std::string q = "'";
  for (char c : s) {
    if (c == '\'')
      q += "'\\''";
    else
      q += c;
  }
  return q + "'";
}

}  // namespace defvol
