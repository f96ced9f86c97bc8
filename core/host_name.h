#pragma once
// This machine's name, as OMPL's logs and a sweep's task records name where a run ran.
#include <unistd.h>

#include <string>

namespace defvol {

/// gethostname(), or "unknown".
inline std::string hostName() {
  char name[256] = {};
  return gethostname(name, sizeof name - 1) == 0 ? name : "unknown";
}

}  // namespace defvol
