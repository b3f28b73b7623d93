#pragma once
// The run's journal (<out>/journal.jsonl, #15 section 4): line 1 is a header (what produced the
// run: experiment file hash, commit, binaries, the flags that change results, the shard), then one
// JSON line per finished episode, appended at once with a single write and fsync. A crash can
// leave only a torn last line (no newline at its end); reading ignores it. --resume goes on from a
// journal, `pe_experiment merge` rebuilds the tables from several (docs/DESIGN.md section 7.1).

#include <cstddef>
#include <mutex>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "tools/pe_experiment/episode_record.hpp"

namespace pe::experiment {

inline constexpr const char* kJournalName = "journal.jsonl";

// The whole record, paths and accounts included, so that tables and figures can be rebuilt from
// it alone. Doubles round-trip exactly; a NaN is written as null and read back as NaN.
nlohmann::json RecordToJson(const EpisodeRecord& record, std::size_t index);
// Throws std::exception (nlohmann's) on a line that is not a record.
EpisodeRecord RecordFromJson(const nlohmann::json& j, std::size_t* index = nullptr);

struct JournalContents {
  nlohmann::json header;                                       // null when the file is empty
  std::vector<std::pair<std::size_t, EpisodeRecord>> records;  // (job index, record), file order
  bool torn_tail = false;      // the last line had no newline: a crash mid-write, ignored
  std::size_t good_bytes = 0;  // the file's length without the torn tail
};

// Reads a journal; throws InputError naming the file and line when a complete line is not JSON,
// the first line is not a header, or the file cannot be read.
JournalContents ReadJournal(const std::string& path);

// Appends lines to a journal: each line with one write(2) and an fsync, from any thread.
class JournalWriter {
 public:
  // Creates the file with `header` as line 1 (replacing any file there), or, with `header` null,
  // opens an existing one for appending after cutting it to `keep_bytes` (a torn tail dropped).
  JournalWriter(const std::string& path, const nlohmann::json& header, std::size_t keep_bytes = 0);
  ~JournalWriter();
  JournalWriter(const JournalWriter&) = delete;
  JournalWriter& operator=(const JournalWriter&) = delete;

  void Append(const nlohmann::json& line);

 private:
  void WriteLine(const std::string& line);
  std::string path_;
  int fd_ = -1;
  std::mutex mutex_;
};

// What differs between two headers: the experiment file's and scenario files' hashes, the commit,
// the binaries' hashes (not their paths: shards may run from different folders), each flag, and,
// with `with_shard`, the shard. One "what: A vs B" phrase per difference; empty when they agree.
std::vector<std::string> HeaderDifferences(const nlohmann::json& a, const nlohmann::json& b,
                                           bool with_shard);

}  // namespace pe::experiment
