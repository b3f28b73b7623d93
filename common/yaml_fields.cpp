#include "common/yaml_fields.hpp"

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

bool YamlView::Has(const std::string& key) const { return node_.IsMap() && node_[key]; }

YAML::Node YamlView::Field(const std::string& key) const {
  if (!node_.IsMap()) Fail("", "expected a mapping");
  YAML::Node n = node_[key];
  if (!n) Fail(key, "missing required field");
  return n;
}

YamlView YamlView::Child(const std::string& key) const {
  YAML::Node n = Field(key);
  return YamlView(n, file_, path_.empty() ? key : path_ + "." + key);
}

std::size_t YamlView::Size() const { return node_.IsSequence() ? node_.size() : 0; }

YamlView YamlView::Element(std::size_t i) const {
  std::ostringstream p;
  p << path_ << "[" << i << "]";
  return YamlView(node_[i], file_, p.str());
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
