#include "tools/pe_experiment/emit.hpp"

#include <sys/stat.h>

#include <filesystem>
#include <fstream>
#include <sstream>
#include <stdexcept>

#include "common/input_error.hpp"

namespace pe::experiment {
namespace {

namespace fs = std::filesystem;

void WriteScript(const std::string& path, const std::string& text) {
  {
    std::ofstream out(path, std::ios::binary | std::ios::trunc);
    out << text;
    if (!out.flush()) throw std::runtime_error("cannot write " + path);
  }
  if (chmod(path.c_str(), 0755) != 0)
    throw std::runtime_error("cannot make " + path + " executable");
}

// A bash function: stops (exit 2) where LCM's multicast group has no route, naming the fix that
// tools/setup.sh applies; every episode's processes would otherwise fail to open their bus.
std::string RouteCheckFunction() {
  return R"sh(check_lcm_route() {
  PATH="$PATH:/usr/sbin:/sbin"  # where Debian keeps ip, outside a user's PATH
  if ! command -v ip >/dev/null 2>&1; then
    echo "pe_experiment on $(uname -n): no 'ip' command to check LCM's multicast route (Debian package iproute2)" >&2
    exit 2
  fi
  if ! ip route get 239.255.76.67 >/dev/null 2>&1; then
    echo "pe_experiment on $(uname -n): LCM's multicast group 239.255.76.67 has no route, so no episode can start. Fix (as root; tools/setup.sh does the same): ip link set lo multicast on; ip route add 224.0.0.0/4 dev lo" >&2
    exit 2
  fi
}
)sh";
}

// Bash lines that play shard "$i" (checked to be 1..N): the user's command with --shard and --out
// added, --resume when the shard's folder has a journal already (a requeued or rerun shard plays
// only what it lacks). `prefix` goes before the command (exec, or nothing).
std::string ShardCommand(const EmitRequest& r, const std::string& extra_args,
                         const std::string& prefix) {
  const std::string n = std::to_string(r.shards);
  std::ostringstream s;
  s << "case \"$i\" in\n"
    << "  '' | *[!0-9]*) echo \"pe_experiment: shard '$i' is not a number 1.." << n
    << "\" >&2; exit 2 ;;\n"
    << "esac\n"
    << "if [ \"$i\" -lt 1 ] || [ \"$i\" -gt " << n << " ]; then\n"
    << "  echo \"pe_experiment: shard $i is not in 1.." << n << "\" >&2\n"
    << "  exit 2\n"
    << "fi\n"
    << "check_lcm_route\n"
    << "out=" << ShellQuote(r.out_dir) << "/shard_\"$i\"\n"
    << "resume=()\n"
    << "if [ -s \"$out/journal.jsonl\" ]; then resume=(--resume); fi\n"
    << prefix << ShellQuote(r.binary) << " \\\n  " << ShellQuote(r.experiment);
  for (const std::string& a : r.run_args) s << " \\\n  " << ShellQuote(a);
  s << extra_args << " \\\n  --shard=\"$i/" << n
    << "\" --out=\"$out\" ${resume[@]+\"${resume[@]}\"}";
  return s.str();
}

// Bash lines that merge the N shards into out_dir.
std::string MergeCommand(const EmitRequest& r) {
  std::ostringstream s;
  s << "shards=()\n"
    << "for ((i = 1; i <= " << r.shards << "; i++)); do shards+=(" << ShellQuote(r.out_dir)
    << "/shard_\"$i\"); done\n"
    << "exec " << ShellQuote(r.binary) << " merge \"${shards[@]}\" --out=" << ShellQuote(r.out_dir)
    << "\n";
  return s.str();
}

std::string Banner(const EmitRequest& r, const std::string& what) {
  return "#!/bin/bash\n# Written by pe_experiment --emit " + r.engine + " --shards " +
         std::to_string(r.shards) + " for " + r.experiment + ": " + what + "\n";
}

std::vector<std::string> EmitSlurm(const EmitRequest& r) {
  // Slurm expands % in --output and splits #SBATCH lines at blanks: such a folder would put the
  // logs somewhere else.
  if (r.out_dir.find_first_of("% \t\n") != std::string::npos) {
    throw InputError("--emit slurm: --out " + r.out_dir +
                     " has a blank or '%', which #SBATCH --output cannot take");
  }
  const std::string dir = r.out_dir + "/slurm";
  const std::string logs = dir + "/logs";
  fs::create_directories(logs);  // sbatch does not create the folder of --output

  std::ostringstream shards;
  shards << Banner(r, "one shard per array task (shard I = task I), output in shard_I/.")
         << "#SBATCH --job-name=" << r.job_name << "\n"
         << "#SBATCH --array=1-" << r.shards << "\n"
         << "#SBATCH --output=" << logs << "/shard_%a.log\n";
  // -j given: that many cores for each task. Not given: each shard uses what Slurm allotted.
  std::string jobs_arg;
  if (r.jobs > 0) {
    shards << "#SBATCH --cpus-per-task=" << r.jobs << "\n";
  } else {
    jobs_arg = " \\\n  --jobs=\"${SLURM_CPUS_PER_TASK:-$(nproc)}\"";
  }
  shards << "set -euo pipefail\n\n"
         << RouteCheckFunction() << "\n"
         << "i=${SLURM_ARRAY_TASK_ID:-}\n"
         << ShardCommand(r, jobs_arg, "exec ") << "\n";
  WriteScript(dir + "/shards.sbatch", shards.str());

  std::ostringstream merge;
  merge << Banner(r, "merges shard_1 .. shard_" + std::to_string(r.shards) + " into " + r.out_dir +
                         "/ (submit.sh starts it once every shard succeeded).")
        << "#SBATCH --job-name=" << r.job_name << "_merge\n"
        << "#SBATCH --output=" << logs << "/merge.log\n"
        << "set -euo pipefail\n"
        << MergeCommand(r);
  WriteScript(dir + "/merge.sbatch", merge.str());

  std::ostringstream submit;
  submit << Banner(r,
                   "submits the shards (a job array) and the merge, which waits for all of them.")
         << "# Arguments go to both sbatch calls, e.g. --partition=P --time=2:00:00.\n"
         << "# Submit again after a failure: each shard goes on from its journal (--resume).\n"
         << "set -euo pipefail\n"
         << "array=$(sbatch --parsable \"$@\" " << ShellQuote(dir + "/shards.sbatch") << ")\n"
         << "array=${array%%;*}\n"
         << "merge=$(sbatch --parsable --dependency=afterok:\"$array\" \"$@\" "
         << ShellQuote(dir + "/merge.sbatch") << ")\n"
         << "echo \"pe_experiment: shards: job array $array (" << r.shards << " tasks, logs in "
         << logs << "/); merge: job ${merge%%;*}, into " << r.out_dir
         << "/, once every shard succeeded\"\n";
  WriteScript(dir + "/submit.sh", submit.str());
  return {dir + "/submit.sh", dir + "/shards.sbatch", dir + "/merge.sbatch"};
}

std::vector<std::string> EmitParallel(const EmitRequest& r) {
  const std::string dir = r.out_dir + "/parallel";
  const std::string logs = dir + "/logs";
  fs::create_directories(logs);
  const std::string shard_script = dir + "/shard.sh";
  const std::string n = std::to_string(r.shards);

  std::ostringstream shard;
  shard << Banner(r, "plays shard I (bash shard.sh I) into shard_I/, output in logs/shard_I.log;")
        << "# bash shard.sh --check-route only checks this host's multicast route.\n"
        << "set -euo pipefail\n\n"
        << RouteCheckFunction() << "\n"
        << "if [ \"${1:-}\" = --check-route ]; then check_lcm_route; exit 0; fi\n"
        << "i=${1:-}\n"
        << "log=" << ShellQuote(logs) << "/shard_\"$i\".log\n"
        << ShardCommand(r, "", "") << " >\"$log\" 2>&1 && rc=0 || rc=$?\n"
        << "echo \"shard $i/" << n << " on $(uname -n): exit $rc, log $log\"\n"
        << "if [ \"$rc\" -ne 0 ]; then tail -n 5 \"$log\"; fi\n"
        << "exit \"$rc\"\n";
  WriteScript(shard_script, shard.str());

  // The commands GNU parallel hands to each host's login shell.
  const std::string check = ShellQuote("bash " + ShellQuote(shard_script) + " --check-route");
  const std::string play = ShellQuote("bash " + ShellQuote(shard_script) + " {}");
  std::ostringstream run;
  run << Banner(r, "runs the shards with GNU parallel on the --sshlogin hosts, then merges them.")
      << "# One shard at a time per host. Every host must see " << r.out_dir << ",\n"
      << "# the experiment and " << r.binary << " at these paths (a shared file system).\n"
      << "# Arguments go to GNU parallel (e.g. --sshloginfile FILE). Run again after a failure:\n"
      << "# each shard goes on from its journal (--resume).\n"
      << "set -uo pipefail\n"
      << "if ! command -v parallel >/dev/null 2>&1; then\n"
      << "  echo \"pe_experiment: GNU parallel is not installed (Debian package parallel)\" >&2\n"
      << "  exit 2\n"
      << "fi\n"
      << "hosts=" << ShellQuote(r.sshlogin) << "\n"
      << "# LCM's multicast route on every host first: no shard starts where none can play.\n"
      << "if ! parallel --nonall --tag --sshlogin \"$hosts\" \"$@\" " << check << "; then\n"
      << "  echo \"pe_experiment: a host has no multicast route for LCM (above); no shard was "
         "started\" >&2\n"
      << "  exit 2\n"
      << "fi\n"
      << "parallel --jobs 1 --sshlogin \"$hosts\" --joblog " << ShellQuote(logs + "/joblog")
      << " \"$@\" " << play << " ::: $(seq 1 " << n << ")\n"
      << "failed=$?\n"
      << "if [ \"$failed\" -ne 0 ]; then\n"
      << "  echo \"pe_experiment: $failed of " << n << " shards failed (logs in " << logs
      << "/); nothing merged. Run this script again: each shard goes on from its journal\" >&2\n"
      << "  exit 1\n"
      << "fi\n"
      << MergeCommand(r);
  WriteScript(dir + "/run.sh", run.str());
  return {dir + "/run.sh", shard_script};
}

}  // namespace

std::string ShellQuote(const std::string& text) {
  std::string out = "'";
  for (const char c : text) {
    if (c == '\'') {
      out += "'\\''";
    } else {
      out += c;
    }
  }
  return out + "'";
}

std::vector<std::string> EmitScripts(const EmitRequest& request) {
  if (request.engine == "slurm") return EmitSlurm(request);
  if (request.engine == "parallel") return EmitParallel(request);
  throw InputError("--emit " + request.engine + ": expected slurm or parallel");
}

}  // namespace pe::experiment
