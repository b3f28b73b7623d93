#pragma once
// Reading settings from YAML with a unit, a range and a default each, and errors that name the
// file and the field. Every settings loader goes through these helpers.

#include <yaml-cpp/yaml.h>

#include <map>
#include <memory>
#include <set>
#include <string>
#include <vector>

#include "common/input_error.hpp"

namespace pe {

// A YAML mapping together with where it came from, for error messages ("arena.yaml:
// robots[0].x_m").
//
// A view remembers, with the views made from it, every key a loader asked for (read or tested
// with Has), so that RejectUnknownKeys can refuse a typo instead of silently using the default.
class YamlView {
 public:
  YamlView(YAML::Node node, std::string file, std::string path = "")
      : node_(std::move(node)),
        file_(std::move(file)),
        path_(std::move(path)),
        ledger_(std::make_shared<Ledger>()) {}

  // Loads a file; throws InputError naming it when missing or not valid YAML.
  static YamlView LoadFile(const std::string& file);

  bool Has(const std::string& key) const;
  YamlView Child(const std::string& key) const;  // required mapping
  YamlView Element(std::size_t i) const;         // sequence element
  std::size_t Size() const;                      // sequence length
  bool IsSequence() const { return node_.IsSequence(); }
  bool IsMap() const { return node_.IsMap(); }

  // Required fields.
  double Double(const std::string& key, double min, double max) const;
  int Int(const std::string& key, int min, int max) const;
  std::string String(const std::string& key) const;
  bool Bool(const std::string& key) const;
  // Optional fields: the default when absent; a present field must still be valid.
  double Double(const std::string& key, double min, double max, double fallback) const;
  int Int(const std::string& key, int min, int max, int fallback) const;
  std::string String(const std::string& key, const std::string& fallback) const;
  bool Bool(const std::string& key, bool fallback) const;

  // The field itself, for values the helpers above do not parse (a list, a 0/1 flag); counts as
  // asked for. Null when absent.
  YAML::Node Raw(const std::string& key) const;

  // Throws InputError naming the file, the first key (in file order) that no loader asked for in
  // any mapping read through this view or the views made from it, and the nearest known key of
  // that mapping. Call once, on the root, after the whole file is read.
  void RejectUnknownKeys() const;

  // "file: path.key" for messages.
  std::string Where(const std::string& key = "") const;
  [[noreturn]] void Fail(const std::string& key, const std::string& what) const;

  const YAML::Node& node() const { return node_; }
  const std::string& file() const { return file_; }

 private:
  struct Asked {
    YAML::Node node;
    std::set<std::string> keys;
  };
  // Mappings by path ("robots[0].start"), in the order first asked.
  struct Ledger {
    std::vector<std::string> order;
    std::map<std::string, Asked> maps;
  };
  YamlView(YAML::Node node, std::string file, std::string path, std::shared_ptr<Ledger> ledger)
      : node_(std::move(node)),
        file_(std::move(file)),
        path_(std::move(path)),
        ledger_(std::move(ledger)) {}
  void Note(const std::string& key) const;
  YAML::Node Field(const std::string& key) const;

  YAML::Node node_;
  std::string file_;
  std::string path_;
  std::shared_ptr<Ledger> ledger_;
};

// The candidate nearest to `word` by edit distance (the first of equals); empty when there are
// none.
std::string NearestWord(const std::string& word, const std::set<std::string>& candidates);

}  // namespace pe
