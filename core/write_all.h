#pragma once
// write(2) until every byte is out: it may write less than asked, or be interrupted by a signal.
#include <string_view>

namespace defvol {

/// Writes all of `bytes` to the file descriptor; false on an error (errno says which).
bool writeAll(int fd, std::string_view bytes);

}  // namespace defvol
