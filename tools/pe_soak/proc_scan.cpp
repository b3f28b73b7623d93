#include "tools/pe_soak/proc_scan.hpp"

#include <filesystem>
#include <fstream>
#include <sstream>

namespace pe::soak {
namespace {

namespace fs = std::filesystem;

std::string ReadAll(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

// The process state letter from /proc/<pid>/stat ('Z' for a zombie).
char State(pid_t pid) {
  const std::string stat = ReadAll("/proc/" + std::to_string(pid) + "/stat");
  const auto close = stat.rfind(')');
  return close == std::string::npos || close + 2 >= stat.size() ? '?' : stat[close + 2];
}

}  // namespace

std::vector<ProcInfo> FindProcesses(const std::string& marker) {
  std::vector<ProcInfo> found;
  std::error_code ec;
  for (const auto& entry : fs::directory_iterator("/proc", ec)) {
    const std::string name = entry.path().filename().string();
    if (name.empty() || name.find_first_not_of("0123456789") != std::string::npos) continue;
    std::string cmd = ReadAll(entry.path().string() + "/cmdline");
    if (cmd.empty()) continue;
    const std::string argv0 = cmd.substr(0, cmd.find('\0'));
    for (char& c : cmd) {
      if (c == '\0') c = ' ';
    }
    if (cmd.find(marker) == std::string::npos) continue;
    const pid_t pid = static_cast<pid_t>(std::stol(name));
    if (State(pid) == 'Z') continue;
    found.push_back({pid, fs::path(argv0).filename().string(), cmd});
  }
  return found;
}

std::optional<MemoryKb> ReadMemory(pid_t pid) {
  std::ifstream in("/proc/" + std::to_string(pid) + "/status");
  if (!in) return std::nullopt;
  MemoryKb m;
  bool any = false;
  std::string line;
  while (std::getline(in, line)) {
    if (line.rfind("VmHWM:", 0) == 0) {
      m.hwm_kb = std::stol(line.substr(6));
      any = true;
    } else if (line.rfind("VmRSS:", 0) == 0) {
      m.rss_kb = std::stol(line.substr(6));
      any = true;
    }
  }
  return any ? std::optional<MemoryKb>(m) : std::nullopt;
}

int CountFds(pid_t pid) {
  std::error_code ec;
  int n = 0;
  for (auto it = fs::directory_iterator("/proc/" + std::to_string(pid) + "/fd", ec);
       !ec && it != fs::directory_iterator(); it.increment(ec)) {
    ++n;
  }
  return ec && n == 0 ? -1 : n;
}

}  // namespace pe::soak
