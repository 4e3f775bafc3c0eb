#pragma once
// Runs a shell command line as a user would (through sh), and returns its exit code (-1 if a
// signal ended it) and what it printed on both streams; run_in_terminal does the same on a
// pseudo-terminal of a given width, as an interactive user sees it (the terminal turns each
// "\n" into "\r\n").
#include <pty.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cerrno>

#include <array>
#include <cstdio>
#include <string>

namespace bsph::test {

struct CommandResult {
  int code;
  std::string output;  // stdout and stderr together
};

inline CommandResult run_command(const std::string& command_line) {
  const std::string cmd = command_line + " 2>&1";
  FILE* p = popen(cmd.c_str(), "r");
  std::string out;
  std::array<char, 4096> buf;
  while (std::size_t n = fread(buf.data(), 1, buf.size(), p)) out.append(buf.data(), n);
  const int status = pclose(p);
  return {WIFEXITED(status) ? WEXITSTATUS(status) : -1, out};
}

inline CommandResult run_in_terminal(const std::string& command_line, int columns) {
  winsize size{};
  size.ws_col = static_cast<unsigned short>(columns);
  size.ws_row = 24;
  int fd = -1;
  const pid_t pid = forkpty(&fd, nullptr, nullptr, &size);
  if (pid < 0) return {-1, "forkpty failed"};
  if (pid == 0) {
    execl("/bin/sh", "sh", "-c", command_line.c_str(), static_cast<char*>(nullptr));
    _exit(127);
  }
  std::string out;
  std::array<char, 4096> buf;
  for (;;) {  // until the child closes the terminal (read then fails with EIO)
    const ssize_t n = read(fd, buf.data(), buf.size());
    if (n > 0) out.append(buf.data(), static_cast<std::size_t>(n));
    else if (n < 0 && errno == EINTR) continue;
    else break;
  }
  int status = 0;
  waitpid(pid, &status, 0);
  close(fd);
  return {WIFEXITED(status) ? WEXITSTATUS(status) : -1, out};
}

}  // namespace bsph::test
