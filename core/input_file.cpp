#include "core/input_file.h"

#include <cerrno>
#include <cstring>
#include <filesystem>
#include <fstream>

namespace defvol {

namespace fs = std::filesystem;

namespace {

/// What a path that is not a regular file is, in words.
const char* kindOf(fs::file_type type) {
  switch (type) {
    case fs::file_type::directory:
      return "a directory";
    case fs::file_type::fifo:
      return "a FIFO (named pipe)";
    case fs::file_type::character:
      return "a character device";
    case fs::file_type::block:
      return "a block device";
    case fs::file_type::socket:
      return "a socket";
    default:
      return "not a regular file";
  }
}

std::string megabytes(std::uintmax_t bytes) {
  return std::to_string((bytes + (1u << 20) - 1) >> 20) + " MB";
}

}  // namespace

std::string notARegularFile(const std::string& path) {
  std::error_code ec;
  const fs::file_type type = fs::status(path, ec).type();
  if (type == fs::file_type::regular || type == fs::file_type::not_found ||
      type == fs::file_type::none)
    return "";
  return kindOf(type);
}

Status checkInputFile(const std::string& path, std::string_view what) {
  const std::string role(what);
  std::error_code ec;
  const fs::file_status st = fs::status(path, ec);
  if (st.type() == fs::file_type::not_found)
    return Error{path + ": " + role + " not found"};
  if (ec)
    return Error{path + ": cannot open the " + role + ": " + ec.message()};
  if (st.type() != fs::file_type::regular)
    return Error{path + ": the " + role + " is " + kindOf(st.type()) + ", not a file"};
  return Ok{};
}

Result<std::string> readInputFile(const std::string& path, std::string_view what,
                                  std::uintmax_t max_bytes) {
  if (Status ok = checkInputFile(path, what); !ok)
    return ok.error();
  const std::string role(what);
  std::error_code ec;
  const std::uintmax_t size = fs::file_size(path, ec);
  if (!ec && size > max_bytes)
    return Error{path + ": the " + role + " is " + megabytes(size) + ", more than the " +
                 megabytes(max_bytes) + " defvol reads as a " + role};
  std::ifstream in(path, std::ios::binary);
  if (!in)
    return Error{path + ": cannot open the " + role + ": " + std::strerror(errno)};
  std::string bytes;
  char buffer[1 << 16];
  while (in.read(buffer, sizeof buffer) || in.gcount() > 0) {
    bytes.append(buffer, static_cast<size_t>(in.gcount()));
    if (bytes.size() > max_bytes)
      return Error{path + ": the " + role + " grew past the " + megabytes(max_bytes) +
                   " defvol reads as a " + role + " while it was read"};
  }
  if (in.bad())
    return Error{path + ": cannot read the " + role + ": " + std::strerror(errno)};
  return bytes;
}

}  // namespace defvol
