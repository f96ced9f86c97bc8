#pragma once
// A sentence from its parts, numbers written with six significant digits: for the messages
// that say why a path or a state breaks a promise.
#include <sstream>
#include <string>

namespace defvol {

template <typename... Parts>
std::string words(const Parts&... parts) {
  std::ostringstream out;
  out.precision(6);
  (out << ... << parts);
  return out.str();
}

}  // namespace defvol
