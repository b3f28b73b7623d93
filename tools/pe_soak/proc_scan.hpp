#pragma once
// Reads /proc: the processes whose command line contains a marker (an episode's LCM URL), their
// memory figures, and a process's open file descriptors. Linux only.

#include <sys/types.h>

#include <optional>
#include <string>
#include <vector>

namespace pe::soak {

struct ProcInfo {
  pid_t pid = 0;
  std::string kind;  // basename of argv[0]: pe_sim, pe_agent, lcm-logger, ...
  std::string cmdline;
};

struct MemoryKb {
  long hwm_kb = 0;  // VmHWM: peak resident set
  long rss_kb = 0;  // VmRSS: resident set now
};

// Every live (not zombie) process whose command line contains `marker`.
std::vector<ProcInfo> FindProcesses(const std::string& marker);
// VmHWM and VmRSS of a process; nullopt when it is gone.
std::optional<MemoryKb> ReadMemory(pid_t pid);
// Open file descriptors of a process (-1 when it is gone).
int CountFds(pid_t pid);

}  // namespace pe::soak
