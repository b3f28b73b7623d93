#pragma once
// Test support: start a real process with a bounded life, and give each test its own LCM URL.
// A Process that goes out of scope is killed (SIGTERM, then SIGKILL), so no test leaves one behind.

#include <sys/types.h>

#include <chrono>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "tools/launch/child_process.hpp"

namespace pe::test {

class Process {
 public:
  // Starts argv[0] (a path) with its stdout and stderr captured to files in a temporary folder.
  explicit Process(std::vector<std::string> argv);

  pid_t pid() const { return child_->pid(); }
  // Waits up to `timeout` for the exit; returns the exit code (128 + signal when killed), or
  // nullopt on timeout (the process keeps running).
  std::optional<int> Wait(std::chrono::milliseconds timeout);
  bool Running();
  void Signal(int sig);
  // Ends the process: SIGTERM, then SIGKILL after `grace`. Returns its exit code.
  int Stop(std::chrono::milliseconds grace = std::chrono::milliseconds(2000));

  std::string Stdout() const;
  std::string Stderr() const;
  // The last non-empty line of stdout.
  std::string LastStdoutLine() const;

 private:
  std::string out_path_;
  std::string err_path_;
  std::unique_ptr<launch::ChildProcess> child_;
};

// Runs a command to completion with a bounded wait; fails the test (and kills it) on timeout.
struct RunResult {
  int exit_code = -1;
  std::string out;
  std::string err;
};
RunResult Run(std::vector<std::string> argv,
              std::chrono::milliseconds timeout = std::chrono::seconds(30));

// An LCM URL no other running test uses: launch::FreshLcmUrl (a free port outside the ephemeral
// range, never twice in this process), ttl=0 so that nothing leaves the machine.
std::string UniqueLcmUrl();

// Path of a built command in the build tree's bin/ folder.
std::string BinPath(const std::string& command);
// Path of a file in the source tree.
std::string SourcePath(const std::string& relative);
// The lines of a text file (none when it cannot be read).
std::vector<std::string> ReadLines(const std::string& path);
// A fresh temporary folder for this test, removed when the test program exits with every test
// passed (kept when one failed, to be read).
std::string TempDir();

}  // namespace pe::test
