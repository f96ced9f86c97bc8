#include "core/atomic_file.h"

#include <fcntl.h>
#include <unistd.h>

#include <cerrno>
#include <csignal>
#include <cstring>
#include <filesystem>

#include "core/input_file.h"
#include "core/write_all.h"

namespace defvol {

namespace {

namespace fs = std::filesystem;

std::string reason() {
  return std::strerror(errno);
}

/// The rename is durable only once the folder's entry is on disk too; a folder that cannot be
/// opened or synced (some file systems refuse) leaves the file written all the same.
void syncFolder(const fs::path& folder) {
  const int fd = ::open(folder.empty() ? "." : folder.c_str(), O_RDONLY | O_DIRECTORY);
  if (fd < 0)
    return;
  ::fsync(fd);
  ::close(fd);
}

/// The temporary file being written, for the signal handler: a process killed by SIGINT or
/// SIGTERM mid-write removes it on the way out. Plain storage, since a handler may only touch
/// that (and call unlink, which is async-signal-safe).
char g_writing[4096] = {};
volatile std::sig_atomic_t g_have_writing = 0;

extern "C" void removeTemporaryAndDie(int sig) {
  if (g_have_writing)
    ::unlink(g_writing);
  std::signal(sig, SIG_DFL);
  std::raise(sig);
}

/// Marks `tmp` as the file being written (or none, with an empty string).
void setWriting(const std::string& tmp) {
  g_have_writing = 0;
  if (tmp.empty() || tmp.size() >= sizeof g_writing)
    return;
  std::memcpy(g_writing, tmp.c_str(), tmp.size() + 1);
  g_have_writing = 1;
}

}  // namespace

void removeTemporariesOnSignals() {
  for (int sig : {SIGINT, SIGTERM, SIGHUP})
    std::signal(sig, removeTemporaryAndDie);
}

Status writeFileAtomically(const std::string& path, std::string_view bytes) {
  const fs::path target(path);
  // The file is renamed over the target, which would replace a device node (as root,
  // /dev/null itself) or fail on a folder with a confusing reason: refuse both up front.
  if (const std::string what = notARegularFile(path); !what.empty())
    return Error{"cannot write " + path + ": it is " + what + ", not a file; name a file"};
  std::error_code ec;
  if (target.has_parent_path())
    fs::create_directories(target.parent_path(), ec);
  if (ec)
    return Error{"cannot create directory " + target.parent_path().string() + ": " + ec.message()};
  const std::string tmp = path + ".tmp";
  setWriting(tmp);
  const int fd = ::open(tmp.c_str(), O_WRONLY | O_CREAT | O_TRUNC | O_CLOEXEC, 0644);
  if (fd < 0) {
    const std::string why = reason();
    setWriting("");
    return Error{"cannot write " + tmp + ": " + why};
  }
  const bool written = writeAll(fd, bytes) && ::fsync(fd) == 0;
  const std::string why = written ? std::string() : reason();
  if (::close(fd) != 0 || !written) {
    const std::string close_why = why.empty() ? reason() : why;
    fs::remove(tmp, ec);
    setWriting("");
    return Error{"failed writing " + tmp + ": " + close_why};
  }
  fs::rename(tmp, target, ec);
  if (ec) {
    fs::remove(tmp, ec);
    setWriting("");
    return Error{"cannot rename " + tmp + " to " + path + ": " + ec.message()};
  }
  setWriting("");
  syncFolder(target.parent_path());
  return Ok{};
}

}  // namespace defvol
