#include "tests/support/process.hpp"

#include <unistd.h>

#include <cstdlib>
#include <filesystem>
#include <stdexcept>

#include "tools/launch/lcm_port.hpp"

namespace pe::test {

std::string TempDir() {
  // mkdtemp, not pid + counter: a reused pid would find an old run's folder, files and all.
  std::string path = (std::filesystem::temp_directory_path() / "pe_test_XXXXXX").string();
  if (mkdtemp(path.data()) == nullptr) {
    throw std::runtime_error("TempDir: mkdtemp failed for " + path);
  }
  return path;
}

Process::Process(std::vector<std::string> argv) {
  const std::string dir = TempDir();
  out_path_ = dir + "/stdout";
  err_path_ = dir + "/stderr";
  child_ = std::make_unique<launch::ChildProcess>(std::move(argv), out_path_, err_path_);
}

std::optional<int> Process::Wait(std::chrono::milliseconds timeout) {
  return child_->Wait(timeout);
}
bool Process::Running() { return child_->Running(); }
void Process::Signal(int sig) { child_->Signal(sig); }
int Process::Stop(std::chrono::milliseconds grace) { return child_->Stop(grace); }

std::string Process::Stdout() const { return launch::ReadTextFile(out_path_); }
std::string Process::Stderr() const { return launch::ReadTextFile(err_path_); }
std::string Process::LastStdoutLine() const { return launch::LastLine(Stdout()); }

RunResult Run(std::vector<std::string> argv, std::chrono::milliseconds timeout) {
  Process p(std::move(argv));
  RunResult r;
  const auto code = p.Wait(timeout);
  if (code) {
    r.exit_code = *code;
  } else {
    p.Stop();
    r.exit_code = -999;  // timed out: the caller's expectation fails visibly
  }
  r.out = p.Stdout();
  r.err = p.Stderr();
  return r;
}

std::string UniqueLcmUrl() { return launch::FreshLcmUrl(); }

std::string BinPath(const std::string& command) { return std::string(PE_BIN_DIR) + "/" + command; }
std::string SourcePath(const std::string& relative) {
  return std::string(PE_SOURCE_DIR) + "/" + relative;
}

}  // namespace pe::test
