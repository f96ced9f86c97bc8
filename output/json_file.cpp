#include "output/json_file.h"

#include "core/atomic_file.h"

namespace defvol {

std::string jsonText(const nlohmann::json& j) {
  return j.dump(1) + '\n';
}

Status writeJsonFile(const std::string& path, const nlohmann::json& j) {
  return writeTextFile(path, jsonText(j));
}

Status writeTextFile(const std::string& path, const std::string& text) {
  return writeFileAtomically(path, text);
}

}  // namespace defvol
