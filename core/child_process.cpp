#include "core/child_process.h"

#include <sys/wait.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>

#include "core/write_all.h"

namespace defvol {

Result<std::string> runInChildProcess(const std::function<std::string()>& work) {
  int fds[2];
  if (::pipe(fds) != 0)
    return Error{std::string("cannot start a child process (pipe): ") + std::strerror(errno)};
  const pid_t pid = ::fork();
  if (pid < 0) {
    ::close(fds[0]);
    ::close(fds[1]);
    return Error{std::string("cannot start a child process (fork): ") + std::strerror(errno)};
  }
  if (pid == 0) {
    // The child: the work's bytes, then _exit, which runs no destructors or atexit handlers
    // (they belong to the parent) and flushes none of the parent's stdio buffers.
    ::close(fds[0]);
    const bool ok = writeAll(fds[1], work());
    ::_exit(ok ? 0 : 3);
  }
  ::close(fds[1]);
  std::string bytes;
  char buffer[1 << 16];
  for (;;) {
    const ssize_t n = ::read(fds[0], buffer, sizeof buffer);
    if (n < 0 && errno == EINTR)
      continue;
    if (n <= 0)
      break;
    bytes.append(buffer, static_cast<size_t>(n));
  }
  ::close(fds[0]);
  int status = 0;
  while (::waitpid(pid, &status, 0) < 0 && errno == EINTR) {
  }
  if (WIFSIGNALED(status))
    return Error{std::string("crashed (") + ::strsignal(WTERMSIG(status)) + ")"};
  if (!WIFEXITED(status) || WEXITSTATUS(status) != 0)
    return Error{"stopped early (exit status " + std::to_string(WEXITSTATUS(status)) + ")"};
  return bytes;
}

}  // namespace defvol
