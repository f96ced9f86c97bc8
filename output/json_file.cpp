#include "output/json_file.h"

#include "core/atomic_file.h"

namespace defvol {

Status writeJsonFile(const std::string& path, const nlohmann::json& j) {
  return writeTextFile(path, j.dump(1) + '\n');
}

Status writeTextFile(const std::string& path, const std::string& text) {
  return writeFileAtomically(path, text);
}

}  // namespace defvol
