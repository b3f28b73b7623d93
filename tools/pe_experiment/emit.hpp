#pragma once
// pe_experiment --emit slurm|parallel --shards N: scripts that run one experiment as N shards on an
// existing engine (a Slurm job array, or GNU parallel over ssh hosts) and then merge the shards.
// Every shard is the same pe_experiment command with --shard I/N and --out DIR/shard_I; the merge
// writes the whole run's outputs into DIR (docs/DESIGN.md section 7.1).

#include <string>
#include <vector>

namespace pe::experiment {

struct EmitRequest {
  std::string engine;      // "slurm" or "parallel"
  int shards = 1;          // N
  std::string out_dir;     // absolute: shards in out_dir/shard_I, merged outputs in out_dir
  std::string binary;      // absolute path of pe_experiment
  std::string experiment;  // absolute path of the experiment file
  std::string job_name;    // Slurm's job name
  // The user's run flags, each one word in --flag=value form (a value may start with '-').
  std::vector<std::string> run_args;
  int jobs = 0;          // the user's -j, 0 when not given (each shard then uses its node's cores)
  std::string sshlogin;  // GNU parallel's --sshlogin list (parallel only)
};

// `text` as one word for sh, bash, zsh and csh alike.
std::string ShellQuote(const std::string& text);

// Writes the engine's scripts under out_dir/<engine>/ (and its logs folder); returns the files
// written, the one to start first. Throws std::runtime_error when a file cannot be written.
std::vector<std::string> EmitScripts(const EmitRequest& request);

}  // namespace pe::experiment
