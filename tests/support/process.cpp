#include "tests/support/process.hpp"

#include <gtest/gtest.h>
#include <unistd.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <mutex>
#include <stdexcept>
#include <vector>

#include "tools/launch/lcm_port.hpp"

namespace pe::test {

namespace {

// The folders TempDir made in this test program. At exit they are removed when every test passed
// and kept (for reading) when one failed: a suite run left hundreds behind in /tmp, and a dev
// machine gathered 14,555 of them (5 GB with logs beside them).
std::mutex g_temp_dirs_mutex;
std::vector<std::string>* g_temp_dirs = nullptr;  // never freed: read by the exit handler

void RemoveTempDirsIfPassed() {
  if (::testing::UnitTest::GetInstance()->Failed()) return;
  const std::lock_guard<std::mutex> lock(g_temp_dirs_mutex);
  for (const std::string& dir : *g_temp_dirs) {
    std::error_code ec;
    std::filesystem::remove_all(dir, ec);
  }
}

void RegisterTempDir(const std::string& dir) {
  const std::lock_guard<std::mutex> lock(g_temp_dirs_mutex);
  if (g_temp_dirs == nullptr) {
    g_temp_dirs = new std::vector<std::string>;
    std::atexit(RemoveTempDirsIfPassed);
  }
  g_temp_dirs->push_back(dir);
}

}  // namespace

std::vector<std::string> ReadLines(const std::string& path) {
  std::vector<std::string> lines;
  std::ifstream in(path);
  std::string line;
  while (std::getline(in, line)) lines.push_back(line);
  return lines;
}

std::string TempDir() {
  // mkdtemp, not pid + counter: a reused pid would find an old run's folder, files and all.
  std::string path = (std::filesystem::temp_directory_path() / "pe_test_XXXXXX").string();
  if (mkdtemp(path.data()) == nullptr) {
    throw std::runtime_error("TempDir: mkdtemp failed for " + path);
  }
  RegisterTempDir(path);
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
