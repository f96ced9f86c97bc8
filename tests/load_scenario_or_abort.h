#pragma once
// Tests' scenario loading: a shipped scenario that does not load is a failed test, not a value.
#include <gtest/gtest.h>

#include <cstdlib>
#include <string>

#include "scenario/scenario_loader.h"

namespace defvol {

inline Scenario loadOrAbort(const std::string& path) {
  Result<Scenario> r = loadScenario(path);
  if (!r.ok()) {
    ADD_FAILURE() << r.error().message;
    std::abort();
  }
  return std::move(r).value();
}

}  // namespace defvol
