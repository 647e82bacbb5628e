#include "log/column_role.h"

#include <algorithm>
#include <array>
#include <string>

#include "log/text.h"

namespace valvemap {
namespace {

struct RoleDefinition {
  Role role;
  std::string_view name;
  Quantity quantity;
  // Lower-case aliases, compared with the normalised column name (see NormaliseKey in log/text.h).
  std::array<std::string_view, 6> aliases;
};

constexpr std::array kRoles{
    RoleDefinition{Role::kTime, "t", Quantity::kTime, {"t", "time"}},
    RoleDefinition{Role::kSpool, "x", Quantity::kLength, {"x", "xv", "x_v", "spool", "lvdt"}},
    RoleDefinition{Role::kPressureDrop, "dp", Quantity::kPressure, {"dp", "delta_p"}},
    RoleDefinition{Role::kPressureA, "p1", Quantity::kPressure, {"p1", "pa", "p_a"}},
    RoleDefinition{Role::kPressureB, "p2", Quantity::kPressure, {"p2", "pb", "p_b"}},
    RoleDefinition{Role::kSupply, "ps", Quantity::kPressure, {"ps", "supply"}},
    RoleDefinition{Role::kTank, "pt", Quantity::kPressure, {"pt", "tank"}},
    RoleDefinition{Role::kFlow, "q", Quantity::kFlow, {"q", "flow"}},
    RoleDefinition{Role::kVoltage, "v", Quantity::kVoltage, {"v", "u", "cmd", "voltage", "input"}},
    RoleDefinition{Role::kTemperature, "temp", Quantity::kTemperature, {"temp", "temperature"}},
    RoleDefinition{Role::kAngle, "theta", Quantity::kAngle, {"theta", "angle"}},
    RoleDefinition{
        Role::kCylinder, "cyl", Quantity::kLength, {"cyl", "cylinder", "stroke", "actuator", "piston", "rod_position"}},
    RoleDefinition{Role::kDesiredAngle, "theta_d", Quantity::kAngle, {"theta_d", "desired_angle", "theta_ref"}},
    RoleDefinition{Role::kSpoolCommand, "x_cmd", Quantity::kLength, {"x_cmd", "spool_command", "x_d"}},
};

// A word rule of MatchRoles: a word of `first`, and, when `second` is not empty, another word
// of the header that is in `second`.
struct WordRule {
  Role role;
  std::array<std::string_view, 6> first;
  std::array<std::string_view, 3> second;
  // x and lvdt are the position sensor's names: the spool's, unless a cylinder word is there.
  bool sensor = false;
};

constexpr std::array kWordRules{
    WordRule{Role::kTime, {"time"}, {}},
    WordRule{Role::kSpool, {"spool", "xv"}, {}},
    WordRule{Role::kSpool, {"x", "lvdt"}, {}, true},
    WordRule{Role::kPressureDrop, {"dp"}, {}},
    WordRule{Role::kPressureDrop, {"p", "pressure"}, {"delta", "differential", "drop"}},
    WordRule{Role::kPressureA, {"p1", "pa"}, {}},
    WordRule{Role::kPressureA, {"p", "pressure"}, {"a", "1"}},
    WordRule{Role::kPressureB, {"p2", "pb"}, {}},
    WordRule{Role::kPressureB, {"p", "pressure"}, {"b", "2"}},
    WordRule{Role::kSupply, {"ps", "supply"}, {}},
    WordRule{Role::kSupply, {"p", "pressure"}, {"s", "supply", "pump"}},
    WordRule{Role::kTank, {"pt", "tank"}, {}},
    WordRule{Role::kTank, {"p", "pressure"}, {"t", "tank", "return"}},
    WordRule{Role::kFlow, {"q", "flow"}, {}},
    WordRule{Role::kVoltage, {"v", "u", "cmd", "command", "voltage", "input"}, {}},
    WordRule{Role::kTemperature, {"temp", "temperature"}, {}},
    WordRule{Role::kTemperature, {"t", "temp", "temperature"}, {"oil", "fluid"}},
    WordRule{Role::kAngle, {"theta", "angle", "rvdt"}, {}},
    WordRule{Role::kCylinder, {"cyl", "cylinder", "stroke", "actuator", "piston", "rod"}, {}},
};

// Words that may stand beside a rule's words without naming anything themselves.
constexpr std::array<std::string_view, 11> kFillerWords{
    "pos", "position", "displacement", "rate", "meter", "meas", "measured", "signal", "port", "valve", "arm"};

template <typename Words>
bool Contains(const Words& words, std::string_view word) {
  return std::find(std::begin(words), std::end(words), word) != std::end(words);
}

// `name` lower-cased and split at ' ', '_', '-', '.' (and tabs), empty pieces dropped.
std::vector<std::string> SplitWords(std::string_view name) {
  std::vector<std::string> words(1);
  for (const char c : name) {
    if (c == ' ' || c == '\t' || c == '_' || c == '-' || c == '.') {
      if (!words.back().empty()) words.emplace_back();
    } else {
      words.back() += static_cast<char>(c >= 'A' && c <= 'Z' ? c - 'A' + 'a' : c);
    }
  }
  if (words.back().empty()) words.pop_back();
  return words;
}

const RoleDefinition& Definition(Role role) {
  const auto found =
      std::find_if(kRoles.begin(), kRoles.end(), [role](const RoleDefinition& d) { return d.role == role; });
  VALVEMAP_CHECK(found != kRoles.end());
  return *found;
}

// Position of `role` in kRoles (and AllRoles).
std::size_t RoleIndex(Role role) { return static_cast<std::size_t>(&Definition(role) - kRoles.data()); }

}  // namespace

std::string_view ToString(Role role) { return Definition(role).name; }

std::optional<Role> RoleFromString(std::string_view name) {
  for (const RoleDefinition& definition : kRoles) {
    if (definition.name == name) return definition.role;
  }
  return std::nullopt;
}

const std::vector<Role>& AllRoles() {
  static const std::vector<Role> roles = [] {
    std::vector<Role> all;
    for (const RoleDefinition& definition : kRoles) all.push_back(definition.role);
    return all;
  }();
  return roles;
}

Quantity RoleQuantity(Role role) { return Definition(role).quantity; }

std::optional<Role> RoleFromAlias(std::string_view column_name) {
  // The one case-sensitive alias: "t" is time and "T" temperature, as rigs and the thesis
  // write them; every other alias ignores case.
  if (column_name == "T") return Role::kTemperature;
  const std::string normalised = NormaliseKey(column_name);
  for (const RoleDefinition& definition : kRoles) {
    for (const std::string_view alias : definition.aliases) {
      if (!alias.empty() && alias == normalised) return definition.role;
    }
  }
  return std::nullopt;
}

std::string RoleMatch::Describe() const {
  std::string text = alias ? "alias" : words.size() == 1 ? "word" : "words";
  for (std::size_t i = 0; i < words.size(); ++i) text += (i == 0 ? " \"" : ", \"") + words[i] + "\"";
  return text;
}

std::vector<RoleMatch> MatchRoles(std::string_view column_name) {
  if (const std::optional<Role> role = RoleFromAlias(column_name)) {
    return {RoleMatch{*role, true, {std::string(column_name)}}};
  }
  const std::vector<std::string> words = SplitWords(column_name);
  std::vector<bool> explained(words.size());
  // Per role, in AllRoles order: which words named it; sensor words kept apart.
  std::vector<std::vector<bool>> naming(kRoles.size(), std::vector<bool>(words.size()));
  std::vector<bool> sensor_words(words.size());
  for (std::size_t i = 0; i < words.size(); ++i) {
    if (Contains(kFillerWords, words[i])) explained[i] = true;
  }
  // Marks word `i` (and `j`) as explained and as naming the rule's role.
  const auto fire = [&](const WordRule& rule, std::size_t i, std::size_t j) {
    explained[i] = explained[j] = true;
    if (rule.sensor) {
      sensor_words[i] = true;
    } else {
      naming[RoleIndex(rule.role)][i] = naming[RoleIndex(rule.role)][j] = true;
    }
  };
  for (const WordRule& rule : kWordRules) {
    for (std::size_t i = 0; i < words.size(); ++i) {
      if (!Contains(rule.first, words[i])) continue;
      if (rule.second.front().empty()) fire(rule, i, i);
      for (std::size_t j = 0; j < words.size(); ++j) {
        if (j != i && Contains(rule.second, words[j])) fire(rule, i, j);
      }
    }
  }
  if (words.empty() || std::find(explained.begin(), explained.end(), false) != explained.end()) return {};

  const std::vector<bool>& cylinder = naming[RoleIndex(Role::kCylinder)];
  const bool has_cylinder = std::find(cylinder.begin(), cylinder.end(), true) != cylinder.end();
  std::vector<bool>& sensor_owner = naming[RoleIndex(has_cylinder ? Role::kCylinder : Role::kSpool)];
  for (std::size_t i = 0; i < words.size(); ++i) {
    if (sensor_words[i]) sensor_owner[i] = true;
  }
  std::vector<RoleMatch> matches;
  for (std::size_t r = 0; r < kRoles.size(); ++r) {
    RoleMatch match{kRoles[r].role, false, {}};
    for (std::size_t i = 0; i < words.size(); ++i) {
      if (naming[r][i]) match.words.push_back(words[i]);
    }
    if (!match.words.empty()) matches.push_back(std::move(match));
  }
  return matches;
}

}  // namespace valvemap
