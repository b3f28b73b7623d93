#include "agent/config.hpp"

#include <yaml-cpp/yaml.h>

#include <algorithm>
#include <fstream>
#include <limits>
#include <optional>
#include <sstream>

#include "agent/settings_schema.hpp"
#include "common/yaml_fields.hpp"

namespace pe::agent {
namespace {

// The view of the mapping that holds `s` (`rest`: the key below `v`; a nested map for three-part
// keys); nullopt when a mapping on the way is absent and `s` is optional. Recursive, as
// assigning a YamlView would assign its YAML node's content.
std::optional<YamlView> Holder(const YamlView& v, const Setting& s, const std::string& rest) {
  const std::size_t dot = rest.find('.');
  if (dot == std::string::npos) return v;
  const std::string part = rest.substr(0, dot);
  if (!s.required && !v.Has(part)) return std::nullopt;
  return Holder(v.Child(part), s, rest.substr(dot + 1));  // required: fails naming the mapping
}

void CheckRange(const YamlView& v, const Setting& s, double x) {
  if (s.range.Contains(x)) return;
  std::ostringstream msg;
  msg << "value ";
  if (s.type == SettingType::kInteger) {
    msg << static_cast<long long>(x);
  } else {
    msg << x;
  }
  msg << " is outside " << s.range.Text();
  v.Fail(s.Leaf(), msg.str());
}

std::uint64_t ReadSeed(const YamlView& v, const std::string& key) {
  const std::string text = v.String(key);
  try {
    std::size_t used = 0;
    if (!text.empty() && text[0] == '-') throw std::invalid_argument("negative");
    const unsigned long long value = std::stoull(text, &used, 10);
    if (used != text.size()) throw std::invalid_argument("trailing");
    return value;
  } catch (const std::exception&) {
    v.Fail(key, "expected an unsigned 64-bit integer, got '" + text + "'");
  }
}

// "'a' or 'b'", "'a', 'b' or 'c'".
std::string ChoiceList(const std::vector<std::string>& choices) {
  std::string out;
  for (std::size_t i = 0; i < choices.size(); ++i) {
    if (i) out += i + 1 == choices.size() ? " or " : ", ";
    out += "'" + choices[i] + "'";
  }
  return out;
}

SettingValue ReadValue(const YamlView& v, const Setting& s) {
  const std::string key = s.Leaf();
  switch (s.type) {
    case SettingType::kReal: {
      const double x = v.Double(key, -std::numeric_limits<double>::infinity(),
                                std::numeric_limits<double>::infinity());
      CheckRange(v, s, x);
      return x;
    }
    case SettingType::kInteger: {
      const double x = v.Int(key, std::numeric_limits<int>::min(), std::numeric_limits<int>::max());
      CheckRange(v, s, x);
      return x;
    }
    case SettingType::kFlag:
      return v.Bool(key);
    case SettingType::kChoice: {
      const std::string x = v.String(key);
      if (std::find(s.choices.begin(), s.choices.end(), x) == s.choices.end()) {
        v.Fail(key, "expected " + ChoiceList(s.choices) + ", got '" + x + "'");
      }
      return x;
    }
    case SettingType::kText: {
      const std::string x = v.String(key);
      if (x.empty()) v.Fail(key, "must not be empty");
      return x;
    }
    case SettingType::kSeed:
      return ReadSeed(v, key);
  }
  v.Fail(key, "unknown setting type");
}

// Only the evader knows its goal: whether the goal block is read (and must be there).
bool ReadsGoal(const YamlView& root, AgentConfig& c) {
  if (c.goal) return true;
  if (root.Has("goal")) {
    if (c.role == Role::kPursuer) {
      root.Fail("goal", "the pursuer does not know the evader's goal; remove this block");
    }
    c.goal.emplace();
    return true;
  }
  if (c.role == Role::kEvader) {
    root.Fail("goal", "missing required field (the evader must know its goal)");
  }
  return false;
}

// Every setting of the schema, in its order: the file's value within the schema's range, or the
// schema's default.
AgentConfig FromView(const YamlView& root) {
  AgentConfig c;
  for (const Setting& s : AgentSettings()) {
    if (s.Section() == "goal" && !ReadsGoal(root, c)) continue;
    const std::optional<YamlView> v = Holder(root, s, s.key);
    if (v && (s.required || v->Has(s.Leaf()))) {
      s.set(c, ReadValue(*v, s));
    } else {
      s.set(c, s.default_value);
    }
  }
  if (c.world.width_m / c.world.resolution_m > 20000.0 ||
      c.world.height_m / c.world.resolution_m > 20000.0) {
    root.Child("world").Fail("resolution_m", "gives a grid wider than 20000 cells");
  }
  root.RejectUnknownKeys();
  return c;
}

void Emit(YAML::Emitter& out, const Setting& s, const SettingValue& v) {
  switch (s.type) {
    case SettingType::kReal:
      out << std::get<double>(v);
      return;
    case SettingType::kInteger:
      out << static_cast<int>(std::get<double>(v));
      return;
    case SettingType::kFlag:
      out << std::get<bool>(v);
      return;
    case SettingType::kChoice:
      out << std::get<std::string>(v);
      return;
    case SettingType::kText:
      out << YAML::DoubleQuoted << std::get<std::string>(v);
      return;
    case SettingType::kSeed:
      out << std::to_string(std::get<std::uint64_t>(v));
      return;
  }
}

}  // namespace

std::string RoleName(Role role) { return role == Role::kPursuer ? "pursuer" : "evader"; }

Role ParseRole(const std::string& name, const std::string& where) {
  if (name == "pursuer") return Role::kPursuer;
  if (name == "evader") return Role::kEvader;
  throw InputError(where + ": expected 'pursuer' or 'evader', got '" + name + "'");
}

AgentConfig LoadAgentConfig(const std::string& file) { return FromView(YamlView::LoadFile(file)); }

AgentConfig ParseAgentConfig(const std::string& yaml_text, const std::string& file) {
  YAML::Node node;
  try {
    node = YAML::Load(yaml_text);
  } catch (const YAML::Exception& e) {
    throw InputError(file + ": not valid YAML: " + e.what());
  }
  if (!node.IsMap()) throw InputError(file + ": expected a YAML mapping at the top level");
  return FromView(YamlView(node, file));
}

// Every setting of the schema, in its order; nested maps (the range sensors) in flow style.
std::string AgentConfigToYaml(const AgentConfig& c) {
  YAML::Emitter out;
  out.SetDoublePrecision(std::numeric_limits<double>::max_digits10);
  out << YAML::BeginMap;
  std::string section, nested;  // the maps open now ("" for none)
  for (const Setting& s : AgentSettings()) {
    if (s.Section() == "goal" && !c.goal) continue;
    const std::size_t first = s.key.find('.'), last = s.key.rfind('.');
    const std::string sec = first == std::string::npos ? "" : s.key.substr(0, first);
    const std::string mid = first == last ? "" : s.key.substr(first + 1, last - first - 1);
    if ((sec != section || mid != nested) && !nested.empty()) {
      out << YAML::EndMap;
      nested.clear();
    }
    if (sec != section) {
      if (!section.empty()) out << YAML::EndMap;
      if (!sec.empty()) out << YAML::Key << sec << YAML::Value << YAML::BeginMap;
      section = sec;
    }
    if (mid != nested) {
      out << YAML::Key << mid << YAML::Value << YAML::Flow << YAML::BeginMap;
      nested = mid;
    }
    out << YAML::Key << s.Leaf() << YAML::Value;
    Emit(out, s, s.get(c));
  }
  if (!nested.empty()) out << YAML::EndMap;
  if (!section.empty()) out << YAML::EndMap;
  out << YAML::EndMap;
  return std::string(out.c_str()) + "\n";
}

void SaveAgentConfig(const AgentConfig& config, const std::string& file) {
  std::ofstream f(file);
  if (!f) throw InputError(file + ": cannot open for writing");
  f << AgentConfigToYaml(config);
  if (!f) throw InputError(file + ": write failed");
}

}  // namespace pe::agent
