#include "common/yaml_fields.hpp"

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <sstream>

namespace pe {

YamlView YamlView::LoadFile(const std::string& file) {
  if (!std::filesystem::exists(file)) throw InputError(file + ": file not found");
  try {
    YAML::Node node = YAML::LoadFile(file);
    if (!node.IsMap()) throw InputError(file + ": expected a YAML mapping at the top level");
    return YamlView(node, file);
  } catch (const YAML::Exception& e) {
    throw InputError(file + ": not valid YAML: " + e.what());
  }
}

std::string YamlView::Where(const std::string& key) const {
  std::string p = path_;
  if (!key.empty()) p = p.empty() ? key : p + "." + key;
  return file_ + ": " + (p.empty() ? "(top level)" : p);
}

void YamlView::Fail(const std::string& key, const std::string& what) const {
  throw InputError(Where(key) + ": " + what);
}

void YamlView::Note(const std::string& key) const {
  if (!node_.IsMap()) return;
  auto [it, added] = ledger_->maps.try_emplace(path_);
  if (added) {
    it->second.node = node_;
    ledger_->order.push_back(path_);
  }
  it->second.keys.insert(key);
}

bool YamlView::Has(const std::string& key) const {
  Note(key);
  return node_.IsMap() && node_[key];
}

YAML::Node YamlView::Raw(const std::string& key) const {
  Note(key);
  if (!node_.IsMap()) return YAML::Node();
  const YAML::Node& map = node_;  // const: a missing key must not be inserted
  return map[key];
}

void YamlView::RejectUnknownKeys() const {
  for (const std::string& path : ledger_->order) {
    const Asked& asked = ledger_->maps.at(path);
    for (const auto& kv : asked.node) {
      const std::string key = kv.first.Scalar();
      if (asked.keys.count(key)) continue;
      const YamlView at(asked.node, file_, path, ledger_);
      const std::string near = NearestWord(key, asked.keys);
      at.Fail(key, near.empty() ? "unknown key" : "unknown key (did you mean '" + near + "'?)");
    }
  }
}

std::string NearestWord(const std::string& word, const std::set<std::string>& candidates) {
  std::string best;
  std::size_t best_d = std::string::npos;
  std::vector<std::size_t> row(word.size() + 1);
  for (const std::string& c : candidates) {
    // Levenshtein distance, one row at a time.
    for (std::size_t j = 0; j <= word.size(); ++j) row[j] = j;
    for (std::size_t i = 1; i <= c.size(); ++i) {
      std::size_t diag = row[0];
      row[0] = i;
      for (std::size_t j = 1; j <= word.size(); ++j) {
        const std::size_t up = row[j];
        row[j] = std::min({row[j] + 1, row[j - 1] + 1, diag + (c[i - 1] == word[j - 1] ? 0 : 1)});
        diag = up;
      }
    }
    if (row[word.size()] < best_d) {
      best_d = row[word.size()];
      best = c;
    }
  }
  return best;
}

YAML::Node YamlView::Field(const std::string& key) const {
  Note(key);
  if (!node_.IsMap()) Fail("", "expected a mapping");
  const YAML::Node& map = node_;
  YAML::Node n = map[key];
  if (!n) Fail(key, "missing required field");
  return n;
}

YamlView YamlView::Child(const std::string& key) const {
  YAML::Node n = Field(key);
  return YamlView(n, file_, path_.empty() ? key : path_ + "." + key, ledger_);
}

std::size_t YamlView::Size() const { return node_.IsSequence() ? node_.size() : 0; }

YamlView YamlView::Element(std::size_t i) const {
  std::ostringstream p;
  p << path_ << "[" << i << "]";
  return YamlView(node_[i], file_, p.str(), ledger_);
}

double YamlView::Double(const std::string& key, double min, double max) const {
  YAML::Node n = Field(key);
  double v = 0.0;
  try {
    if (!n.IsScalar()) Fail(key, "expected a number");
    v = n.as<double>();
  } catch (const YAML::Exception&) {
    Fail(key, "expected a number, got '" + n.Scalar() + "'");
  }
  if (!std::isfinite(v)) Fail(key, "must be finite");
  if (v < min || v > max) {
    std::ostringstream msg;
    msg << "value " << v << " is outside [" << min << ", " << max << "]";
    Fail(key, msg.str());
  }
  return v;
}

int YamlView::Int(const std::string& key, int min, int max) const {
  YAML::Node n = Field(key);
  long long v = 0;
  try {
    if (!n.IsScalar()) Fail(key, "expected an integer");
    v = n.as<long long>();
  } catch (const YAML::Exception&) {
    Fail(key, "expected an integer, got '" + n.Scalar() + "'");
  }
  if (v < min || v > max) {
    std::ostringstream msg;
    msg << "value " << v << " is outside [" << min << ", " << max << "]";
    Fail(key, msg.str());
  }
  return static_cast<int>(v);
}

std::string YamlView::String(const std::string& key) const {
  YAML::Node n = Field(key);
  if (!n.IsScalar()) Fail(key, "expected a string");
  return n.Scalar();
}

bool YamlView::Bool(const std::string& key) const {
  YAML::Node n = Field(key);
  try {
    if (!n.IsScalar()) Fail(key, "expected true or false");
    return n.as<bool>();
  } catch (const YAML::Exception&) {
    Fail(key, "expected true or false, got '" + n.Scalar() + "'");
  }
}

double YamlView::Double(const std::string& key, double min, double max, double fallback) const {
  return Has(key) ? Double(key, min, max) : fallback;
}
int YamlView::Int(const std::string& key, int min, int max, int fallback) const {
  return Has(key) ? Int(key, min, max) : fallback;
}
std::string YamlView::String(const std::string& key, const std::string& fallback) const {
  return Has(key) ? String(key) : fallback;
}
bool YamlView::Bool(const std::string& key, bool fallback) const {
  return Has(key) ? Bool(key) : fallback;
}

}  // namespace pe
