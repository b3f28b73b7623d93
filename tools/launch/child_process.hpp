#pragma once
// A child process started by a launcher or a test: its stdout and stderr go to files, it dies with
// its parent (PR_SET_PDEATHSIG), and Stop() ends it with SIGTERM, then SIGKILL, so that nothing is
// left behind.

#include <sys/types.h>

#include <chrono>
#include <optional>
#include <string>
#include <vector>

namespace pe::launch {

class ChildProcess {
 public:
  // Starts argv[0] (a path, or a name looked up on PATH) with stdout and stderr redirected to
  // the given files ("" = /dev/null). Throws std::runtime_error when it cannot start.
  ChildProcess(std::vector<std::string> argv, const std::string& stdout_path,
               const std::string& stderr_path);
  ~ChildProcess();
  ChildProcess(const ChildProcess&) = delete;
  ChildProcess& operator=(const ChildProcess&) = delete;

  pid_t pid() const { return pid_; }
  const std::string& name() const { return name_; }
  // Waits up to `timeout` for the exit; returns the exit code (128 + signal when killed by one),
  // or nullopt when it is still running.
  std::optional<int> Wait(std::chrono::milliseconds timeout);
  bool Running() { return !Wait(std::chrono::milliseconds(0)).has_value(); }
  void Signal(int sig);
  // SIGTERM (or `first_signal`), then SIGKILL after `grace`; returns the exit code.
  int Stop(std::chrono::milliseconds grace, int first_signal = 15);

 private:
  pid_t pid_ = -1;
  std::string name_;
  std::optional<int> exit_code_;
};

// Reads a whole file ("" when missing).
std::string ReadTextFile(const std::string& path);
// The last non-empty line of a text.
std::string LastLine(const std::string& text);
// The folder that holds the running executable (for finding sibling commands in bin/).
std::string ExecutableDir();

}  // namespace pe::launch
