#pragma once
// The defvol binary run from a test, the way a user's shell runs it.
#include <fcntl.h>
#include <sys/wait.h>
#include <unistd.h>

#include <array>
#include <cstdio>
#include <string>
#include <vector>

namespace defvol::test {

struct CliRun {
  int code = -1;
  std::string out;  // stdout and stderr together
};

/// Runs defvol with args, its stderr (and its stdout, unless `stdout_to` names a file for it)
/// captured; `prefix` goes before the command (environment variables, a cd).
inline CliRun run(const std::string& args, const std::string& stdout_to = "",
                  const std::string& prefix = "") {
  CliRun r;
  const std::string cmd = prefix + std::string(DEFVOL_BINARY) + " " + args + " 2>&1" +
                          (stdout_to.empty() ? "" : " >" + stdout_to);
  FILE* pipe = popen(cmd.c_str(), "r");
  if (!pipe)
    return r;
  std::array<char, 4096> buf{};
  size_t n;
  while ((n = fread(buf.data(), 1, buf.size(), pipe)) > 0)
    r.out.append(buf.data(), n);
  const int status = pclose(pipe);
  r.code = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  return r;
}

/// Starts defvol with args, without a shell, its stdout and stderr into `output`; its pid.
inline pid_t spawn(const std::vector<std::string>& args, const std::string& output = "/dev/null") {
  std::vector<char*> argv = {const_cast<char*>(DEFVOL_BINARY)};
  for (const std::string& a : args)
    argv.push_back(const_cast<char*>(a.c_str()));
  argv.push_back(nullptr);
  const pid_t pid = fork();
  if (pid == 0) {
    const int devnull = open(output.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
    dup2(devnull, 1);
    dup2(devnull, 2);
    execv(DEFVOL_BINARY, argv.data());
    _exit(127);
  }
  return pid;
}

}  // namespace defvol::test
