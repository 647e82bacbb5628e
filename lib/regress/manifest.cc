#include "regress/manifest.h"

#include <toml++/toml.h>

#include <algorithm>
#include <array>
#include <cerrno>
#include <charconv>
#include <cmath>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <set>
#include <sstream>

namespace valvemap::regress {
namespace {

constexpr std::array<const char*, 8> kToleranceKeys = {"sigma", "rel",       "abs",     "max",
                                                       "min",   "poles_rel", "iou_min", "sha256_from"};
constexpr std::array<const char*, 6> kCaseKeys = {"name", "description", "timeout_s", "pipeline", "steps", "check"};
constexpr std::array<const char*, 4> kPipelineKeys = {"description", "timeout_s", "values", "steps"};
constexpr std::array<const char*, 6> kCheckKeys = {"figure", "document", "pointer", "unit", "expected", "k"};
constexpr std::array<const char*, 7> kTemplateKeys = {"name",     "description", "for_each", "timeout_s",
                                                      "pipeline", "steps",       "check"};
constexpr std::array<const char*, 6> kTemplateCheckKeys = {"figure", "document", "pointer", "unit", "min", "max"};

// What a table of the manifest describes: a case, or a template of cases (whose words may hold
// {name} and {path} and whose checks are acceptance limits).
enum class CaseForm { kCase, kTemplate };

SourcePosition Begin(const toml::node& node) {
  return {static_cast<long>(node.source().begin.line), static_cast<long>(node.source().begin.column)};
}

SourcePosition KeyPosition(const toml::key& key) {
  return {static_cast<long>(key.source().begin.line), static_cast<long>(key.source().begin.column)};
}

SourceRange Range(const toml::node& node) {
  return {Begin(node), {static_cast<long>(node.source().end.line), static_cast<long>(node.source().end.column)}};
}

template <std::size_t N>
std::string JoinKeys(const std::array<const char*, N>& keys) {
  std::string text;
  for (const char* key : keys) text += (text.empty() ? "" : ", ") + std::string(key);
  return text;
}

// "a, b or c".
std::string JoinAlternatives(const std::vector<std::string>& words) {
  std::string text;
  for (std::size_t i = 0; i < words.size(); ++i) {
    text += (i == 0 ? "" : i + 1 == words.size() ? " or " : ", ") + words[i];
  }
  return text;
}

// The placeholders {data}, {work} and (templates) {name}, {path}, which no value may take.
constexpr std::array<const char*, 4> kPlaceholderNames = {"data", "work", "name", "path"};

bool IsValueName(const std::string& name) {
  return !name.empty() &&
         std::find(kPlaceholderNames.begin(), kPlaceholderNames.end(), name) == kPlaceholderNames.end() &&
         std::all_of(name.begin(), name.end(),
                     [](char ch) { return std::isalnum(static_cast<unsigned char>(ch)) || ch == '_'; });
}

// A number as a step's word: the shortest text that reads back as the same double (0.2174,
// 3720, 3.45e+06), so a tool parses exactly the value written in [values].
std::string NumberWord(double value) {
  char text[32];
  const std::to_chars_result written = std::to_chars(std::begin(text), std::end(text), value);
  return std::string(text, written.ptr);
}

// The TOML tree of `text`; a syntax error is bad input at its place.
Expected<toml::table> ParseToml(std::string_view text, const std::string& path) {
  try {
    return toml::parse(text, std::string_view(path));
  } catch (const toml::parse_error& e) {
    return BadInputAt(path, static_cast<long>(e.source().begin.line), static_cast<long>(e.source().begin.column),
                      "expected valid TOML: " + std::string(e.description()));
  }
}

// The whole file ("cannot open PATH: reason" when unreadable).
Expected<std::string> ReadText(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) return BadInput("cannot open " + path + ": " + std::strerror(errno));
  std::ostringstream text;
  text << in.rdbuf();
  return text.str();
}

// Reads the manifest's TOML tree into Manifest, with file:line:column on every error.
class ManifestReader {
 public:
  explicit ManifestReader(std::string path) : path_(std::move(path)) {}

  // The named values the steps' {name} placeholders are replaced with (ReadStep).
  void SetValues(NamedValues values) { values_ = std::move(values); }

  std::unexpected<Error> ErrorAt(SourcePosition at, const std::string& message) const {
    return BadInputAt(path_, at.line, at.column, message);
  }
  std::unexpected<Error> ErrorAt(const toml::node& node, const std::string& message) const {
    return ErrorAt(Begin(node), message);
  }

  template <std::size_t N>
  Expected<void> CheckKeys(const toml::table& table, const std::array<const char*, N>& known, const std::string& where,
                           bool tolerance_keys) const {
    for (const auto& [key, node] : table) {
      const bool ok = std::find(known.begin(), known.end(), key.str()) != known.end() ||
                      (tolerance_keys && ToleranceKindFromString(key.str()).has_value());
      if (!ok) {
        return ErrorAt(KeyPosition(key), "unknown key \"" + std::string(key.str()) + "\" in " + where +
                                             " (expected one of: " + JoinKeys(known) +
                                             (tolerance_keys ? ", " + JoinKeys(kToleranceKeys) : std::string()) + ")");
      }
    }
    return {};
  }

  Expected<std::string> String(const toml::table& table, std::string_view key, SourcePosition owner,
                               const std::string& where, bool required) const {
    const toml::node* node = table.get(key);
    if (!node) {
      if (!required) return std::string();
      return ErrorAt(owner, "expected " + std::string(key) + " = \"...\" in " + where);
    }
    if (!node->is_string()) return ErrorAt(*node, "expected a string for " + std::string(key));
    const std::string value = node->as_string()->get();
    if (required && value.empty()) return ErrorAt(*node, "expected a non-empty " + std::string(key));
    return value;
  }

  Expected<double> Number(const toml::node& node, const std::string& what) const {
    if (const auto* f = node.as_floating_point()) return f->get();
    if (const auto* i = node.as_integer()) return static_cast<double>(i->get());
    return ErrorAt(node, "expected a number for " + what);
  }

  Expected<Step> ReadStep(const toml::node& node, CaseForm form) const {
    const toml::array* words = node.as_array();
    if (!words || words->empty()) {
      return ErrorAt(node, "expected a step as a non-empty array of strings, e.g. [\"valvemap\", \"fit\", ...]");
    }
    Step step;
    step.position = Begin(node);
    for (const toml::node& word : *words) {
      if (!word.is_string()) return ErrorAt(word, "expected a string (a word of the command line)");
      Expected<std::string> text = SubstituteValues(word, form);
      if (!text) return std::unexpected(text.error());
      step.args.push_back(std::move(*text));
    }
    const std::string& tool = step.args.front();
    if (std::find(std::begin(kManifestTools), std::end(kManifestTools), tool) == std::end(kManifestTools)) {
      return ErrorAt(*words->get(0), "expected a tool (valvemap, sysid or valvesim), got \"" + tool + "\"");
    }
    const auto redirect = std::find(step.args.begin(), step.args.end(), ">");
    if (redirect != step.args.end()) {
      const auto at = static_cast<std::size_t>(redirect - step.args.begin());
      if (at + 2 != step.args.size() || step.args.back().empty()) {
        return ErrorAt(*words->get(at), "expected \">\" to be followed by one file name, last in the step");
      }
      step.stdout_file = step.args.back();
      step.args.resize(at);
    }
    return step;
  }

  // The word with every {value} of [values] replaced by its text; {data}, {work} and, in a
  // template, {name} and {path} are left for the run (case_run.h, manifest_template.h).
  Expected<std::string> SubstituteValues(const toml::node& word, CaseForm form) const {
    const std::string& text = word.as_string()->get();
    std::string substituted;
    std::size_t copied = 0;
    for (std::size_t open = text.find('{'); open != std::string::npos; open = text.find('{', open + 1)) {
      const std::size_t close = text.find('}', open);
      const std::string name =
          close == std::string::npos ? text.substr(open + 1) : text.substr(open + 1, close - open - 1);
      const bool placeholder =
          name == "data" || name == "work" || (form == CaseForm::kTemplate && (name == "name" || name == "path"));
      const auto value = close == std::string::npos ? values_.end() : values_.find(name);
      if (!placeholder && value == values_.end()) {
        std::vector<std::string> expected = {"{data}", "{work}"};
        if (form == CaseForm::kTemplate) expected.insert(expected.end(), {"{name}", "{path}"});
        for (const auto& [known, unused] : values_) expected.push_back("{" + known + "}");
        return ErrorAt(word, "unknown placeholder \"" +
                                 text.substr(open, close == std::string::npos ? close : close - open + 1) +
                                 "\" (expected " + JoinAlternatives(expected) + ")");
      }
      if (value == values_.end()) continue;
      substituted += text.substr(copied, open - copied) + value->second;
      copied = close + 1;
    }
    return substituted + text.substr(copied);
  }

  // [values] of a pipeline description: name = number or string; a number becomes the
  // shortest text that reads back as it (NumberWord), a string is used as written.
  Expected<NamedValues> ReadValues(const toml::table& root) const {
    NamedValues values;
    const toml::node* node = root.get("values");
    if (!node) return values;
    const toml::table* table = node->as_table();
    if (!table) return ErrorAt(*node, "expected a [values] table of name = number or \"text\"");
    for (const auto& [key, value] : *table) {
      const std::string name(key.str());
      if (!IsValueName(name)) {
        return ErrorAt(KeyPosition(key),
                       "expected a value name of letters, digits and '_' other than data, work, name "
                       "and path, got \"" +
                           name + "\"");
      }
      if (const auto* text = value.as_string()) {
        values[name] = text->get();
      } else if (const auto* integer = value.as_integer()) {
        values[name] = std::to_string(integer->get());
      } else if (const auto* number = value.as_floating_point(); number && std::isfinite(number->get())) {
        values[name] = NumberWord(number->get());
      } else {
        return ErrorAt(value, "expected a finite number or a string for value \"" + name + "\"");
      }
    }
    return values;
  }

  // The `steps` array of a case or a pipeline description; absent or empty is an error only
  // when `required`.
  Expected<std::vector<Step>> ReadSteps(const toml::table& table, SourcePosition owner, const std::string& where,
                                        bool required, CaseForm form = CaseForm::kCase) const {
    std::vector<Step> steps;
    const toml::node* node = table.get("steps");
    if (!node && !required) return steps;
    if (!node || !node->is_array() || (required && node->as_array()->empty())) {
      return ErrorAt(node ? Begin(*node) : owner, "expected steps = [[\"tool\", ...], ...] in " + where);
    }
    for (const toml::node& s : *node->as_array()) {
      Expected<Step> step = ReadStep(s, form);
      if (!step) return std::unexpected(step.error());
      steps.push_back(std::move(*step));
    }
    return steps;
  }

  // timeout_s of a case or a pipeline description: > 0 seconds, `fallback` when absent.
  Expected<double> ReadTimeout(const toml::table& table, const std::string& where, double fallback) const {
    const toml::node* timeout = table.get("timeout_s");
    if (!timeout) return fallback;
    Expected<double> seconds = Number(*timeout, "timeout_s");
    if (!seconds) return std::unexpected(seconds.error());
    if (!(*seconds > 0.0)) return ErrorAt(*timeout, "expected timeout_s > 0 (seconds) in " + where);
    return *seconds;
  }

  // A template's check: figure, document, pointer, unit and the acceptance limits min, max.
  Expected<Check> ReadLimitsCheck(const toml::table& table, Check check) const {
    if (Expected<void> keys = CheckKeys(table, kTemplateCheckKeys, "a template check", false); !keys) {
      return std::unexpected(keys.error());
    }
    check.kind = ToleranceKind::kLimits;
    for (const char* key : {"figure", "document", "pointer", "unit"}) {
      Expected<std::string> value = String(table, key, check.position, "a template check", true);
      if (!value) return std::unexpected(value.error());
      *(key == std::string("figure")     ? &check.figure
        : key == std::string("document") ? &check.document
        : key == std::string("pointer")  ? &check.pointer
                                         : &check.unit) = *value;
    }
    if (check.pointer.front() != '/') {
      return ErrorAt(*table.get("pointer"), "expected a JSON pointer starting with '/', got \"" + check.pointer + "\"");
    }
    for (const char* key : {"min", "max"}) {
      const toml::node* limit = table.get(key);
      if (!limit) continue;
      Expected<double> value = Number(*limit, key);
      if (!value) return std::unexpected(value.error());
      if (!std::isfinite(*value)) return ErrorAt(*limit, "expected a finite number for " + std::string(key));
      (key == std::string("min") ? check.minimum : check.maximum) = *value;
    }
    const std::string where = "check \"" + check.figure + "\"";
    if (!check.minimum && !check.maximum) {
      return ErrorAt(check.position, "expected min and/or max (acceptance limits) in " + where);
    }
    if (check.minimum && check.maximum && *check.minimum > *check.maximum) {
      return ErrorAt(*table.get("max"), "expected max >= min in " + where);
    }
    return check;
  }

  Expected<Check> ReadCheck(const toml::node& node, CaseForm form) const {
    const toml::table* table = node.as_table();
    if (!table) {
      return ErrorAt(node, form == CaseForm::kTemplate ? "expected a [[template.check]] table"
                                                       : "expected a [[case.check]] table");
    }
    Check check;
    // The check's first key in text order locates it (toml++ tables iterate by key name).
    for (const auto& [key, value] : *table) {
      (void)value;
      const SourcePosition p = KeyPosition(key);
      if (check.position.line == 0 || p.line < check.position.line ||
          (p.line == check.position.line && p.column < check.position.column)) {
        check.position = p;
      }
    }
    if (check.position.line == 0) check.position = Begin(node);
    if (form == CaseForm::kTemplate) return ReadLimitsCheck(*table, std::move(check));
    if (Expected<void> keys = CheckKeys(*table, kCheckKeys, "a check", true); !keys)
      return std::unexpected(keys.error());
    Expected<std::string> figure = String(*table, "figure", check.position, "a check", true);
    if (!figure) return std::unexpected(figure.error());
    check.figure = *figure;
    const std::string where = "check \"" + check.figure + "\"";
    Expected<std::string> document = String(*table, "document", check.position, where, true);
    if (!document) return std::unexpected(document.error());
    check.document = *document;

    std::vector<std::pair<std::string, const toml::node*>> tolerance;
    for (const char* key : kToleranceKeys) {
      if (const toml::node* t = table->get(key)) tolerance.emplace_back(key, t);
    }
    if (tolerance.size() != 1) {
      return ErrorAt(tolerance.size() > 1 ? Begin(*tolerance[1].second) : check.position,
                     "expected exactly one tolerance key (" + JoinKeys(kToleranceKeys) + ") in " + where + ", found " +
                         (tolerance.empty() ? std::string("none") : std::to_string(tolerance.size())));
    }
    check.kind = *ToleranceKindFromString(tolerance[0].first);
    const toml::node& tol = *tolerance[0].second;
    if (table->get("k") && check.kind != ToleranceKind::kSigma) {
      return ErrorAt(*table->get("k"), "k belongs to a sigma check; " + where + " has " + tolerance[0].first);
    }
    switch (check.kind) {
      case ToleranceKind::kSigma: {
        if (!tol.is_string() || tol.as_string()->get().empty()) {
          return ErrorAt(tol, "expected sigma = \"/pointer/to/the/standard/error\" in " + where);
        }
        check.sigma_pointer = tol.as_string()->get();
        check.tolerance = 3.0;
        if (const toml::node* k = table->get("k")) {
          Expected<double> value = Number(*k, "k");
          if (!value) return std::unexpected(value.error());
          if (!(*value > 0.0)) return ErrorAt(*k, "expected k > 0 (standard errors)");
          check.tolerance = *value;
        }
        break;
      }
      case ToleranceKind::kSha256:
        if (!tol.is_string() || tol.as_string()->get().empty()) {
          return ErrorAt(tol, "expected sha256_from = \"start of the first digested line\" in " + where);
        }
        check.digest_from = tol.as_string()->get();
        break;
      default: {
        Expected<double> value = Number(tol, tolerance[0].first);
        if (!value) return std::unexpected(value.error());
        const bool bound = check.kind == ToleranceKind::kMax || check.kind == ToleranceKind::kMin;
        if (!std::isfinite(*value) || (!bound && *value < 0.0)) {
          return ErrorAt(tol, "expected a finite " + std::string(bound ? "" : "non-negative ") + "number for " +
                                  tolerance[0].first);
        }
        check.tolerance = *value;
      }
    }

    const bool needs_pointer = check.kind != ToleranceKind::kSha256;
    Expected<std::string> pointer = String(*table, "pointer", check.position, where, needs_pointer);
    if (!pointer) return std::unexpected(pointer.error());
    check.pointer = *pointer;
    for (const std::string* p : {&check.pointer, &check.sigma_pointer}) {
      if (!p->empty() && p->front() != '/') {
        const toml::node* at = p == &check.pointer ? table->get("pointer") : &tol;
        return ErrorAt(*at, "expected a JSON pointer starting with '/', got \"" + *p + "\"");
      }
    }
    // Poles are in rad/s, an IoU and a digest have no unit; every other figure names its unit.
    const bool needs_unit = check.kind != ToleranceKind::kSha256 && check.kind != ToleranceKind::kZoneIou &&
                            check.kind != ToleranceKind::kPoles;
    if (!needs_unit && table->get("unit")) {
      return ErrorAt(*table->get("unit"), "a " + ToString(check.kind) + " check has no unit (" + where + ")");
    }
    Expected<std::string> unit = String(*table, "unit", check.position, where, needs_unit);
    if (!unit) return std::unexpected(unit.error());
    check.unit = needs_unit ? *unit : (check.kind == ToleranceKind::kPoles ? "rad/s" : "1");

    const toml::node* expected = table->get("expected");
    if (!expected) return ErrorAt(check.position, "expected expected = ... in " + where);
    check.expected_range = Range(*expected);
    switch (check.kind) {
      case ToleranceKind::kPoles: {
        const toml::array* poles = expected->as_array();
        if (!poles || poles->empty()) return ErrorAt(*expected, "expected poles as [[re, im], ...] (rad/s)");
        for (const toml::node& pole : *poles) {
          const toml::array* pair = pole.as_array();
          if (!pair || pair->size() != 2) return ErrorAt(pole, "expected a pole as [re, im] (rad/s)");
          Expected<double> re = Number(*pair->get(0), "a pole's real part");
          if (!re) return std::unexpected(re.error());
          Expected<double> im = Number(*pair->get(1), "a pole's imaginary part");
          if (!im) return std::unexpected(im.error());
          check.expected_poles.emplace_back(*re, *im);
        }
        break;
      }
      case ToleranceKind::kZoneIou:
      case ToleranceKind::kSha256:
        if (!expected->is_string() || expected->as_string()->get().empty()) {
          return ErrorAt(*expected, check.kind == ToleranceKind::kSha256
                                        ? "expected the digest as a string of 64 hex digits"
                                        : "expected the expected zone's file (valvemap/zone/1) as a string");
        }
        check.expected_text = expected->as_string()->get();
        break;
      default: {
        Expected<double> value = Number(*expected, "expected");
        if (!value) return std::unexpected(value.error());
        if (!std::isfinite(*value)) return ErrorAt(*expected, "expected a finite number for expected");
        check.expected = *value;
      }
    }
    return check;
  }

  Expected<Case> ReadCase(const toml::node& node, CaseForm form) const {
    const bool is_template = form == CaseForm::kTemplate;
    const std::string kind = is_template ? "template" : "case";
    const toml::table* table = node.as_table();
    if (!table) return ErrorAt(node, "expected a [[" + kind + "]] table");
    Case c;
    c.position = Begin(node);
    if (Expected<void> keys = is_template ? CheckKeys(*table, kTemplateKeys, "a template", false)
                                          : CheckKeys(*table, kCaseKeys, "a case", false);
        !keys) {
      return std::unexpected(keys.error());
    }
    Expected<std::string> name = String(*table, "name", c.position, "a " + kind, !is_template);
    if (!name) return std::unexpected(name.error());
    c.name = is_template && name->empty() ? "{name}" : *name;
    // A template's name is checked once expanded (ExpandTemplates).
    if (!is_template && !IsCaseName(c.name)) return ErrorAt(*table->get("name"), CaseNameExpected(c.name));
    Expected<std::string> description = String(*table, "description", c.position, "a " + kind, false);
    if (!description) return std::unexpected(description.error());
    c.description = *description;
    const std::string where = kind + " \"" + c.name + "\"";
    Expected<double> timeout = ReadTimeout(*table, where, kDefaultStepTimeout_s);
    if (!timeout) return std::unexpected(timeout.error());
    c.step_timeout_s = *timeout;
    if (const toml::node* pipeline = table->get("pipeline")) {
      if (!pipeline->is_string() || pipeline->as_string()->get().empty()) {
        return ErrorAt(*pipeline, "expected pipeline = \"FILE\" (a pipeline description, relative to the manifest)");
      }
      const std::filesystem::path file =
          std::filesystem::absolute(std::filesystem::path(path_)).parent_path() / pipeline->as_string()->get();
      Expected<Pipeline> read = ReadPipeline(file.lexically_normal().string());
      if (!read) return std::unexpected(read.error());
      c.steps = std::move(read->steps);
    }
    // With a pipeline the case's own steps are optional: they run after the pipeline's.
    Expected<std::vector<Step>> steps = ReadSteps(*table, c.position, where, /*required=*/c.steps.empty(), form);
    if (!steps) return std::unexpected(steps.error());
    c.steps.insert(c.steps.end(), steps->begin(), steps->end());
    const toml::node* checks = table->get("check");
    if (!checks || !checks->is_array_of_tables() || checks->as_array()->empty()) {
      return ErrorAt(checks ? Begin(*checks) : c.position, "expected at least one [[" + kind + ".check]] in " + where);
    }
    std::set<std::string> figures;
    for (const toml::node& k : *checks->as_array()) {
      Expected<Check> check = ReadCheck(k, form);
      if (!check) return std::unexpected(check.error());
      if (!figures.insert(check->figure).second) {
        return ErrorAt(check->position, "figure \"" + check->figure + "\" appears twice in " + where);
      }
      c.checks.push_back(std::move(*check));
    }
    return c;
  }

 private:
  std::string path_;
  NamedValues values_;
};

}  // namespace

std::string ToString(ToleranceKind kind) {
  return kind == ToleranceKind::kLimits ? "limits" : kToleranceKeys[static_cast<std::size_t>(kind)];
}

bool IsCaseName(const std::string& name) {
  return !name.empty() && name.front() != '.' && std::all_of(name.begin(), name.end(), [](char ch) {
    return std::isalnum(static_cast<unsigned char>(ch)) || ch == '-' || ch == '_' || ch == '.';
  });
}

std::string CaseNameExpected(const std::string& name) {
  return "expected a case name of letters, digits, '-', '_' and '.' (it names the work directory), got \"" + name +
         "\"";
}

Expected<ToleranceKind> ToleranceKindFromString(std::string_view key) {
  for (std::size_t i = 0; i < kToleranceKeys.size(); ++i) {
    if (key == kToleranceKeys[i]) return static_cast<ToleranceKind>(i);
  }
  return BadInput("unknown tolerance \"" + std::string(key) + "\" (expected one of: " + JoinKeys(kToleranceKeys) + ")");
}

Expected<Manifest> ParseManifest(std::string_view text, const std::string& path) {
  Expected<toml::table> parsed = ParseToml(text, path);
  if (!parsed) return std::unexpected(parsed.error());
  const toml::table& root = *parsed;
  ManifestReader reader(path);
  Manifest manifest;
  manifest.path = path;
  manifest.directory = std::filesystem::absolute(std::filesystem::path(path)).parent_path().lexically_normal().string();
  manifest.text = std::string(text);
  for (const auto& [key, node] : root) {
    if (key.str() != "case" && key.str() != "template" && key.str() != "values") {
      return reader.ErrorAt(KeyPosition(key), "unknown key \"" + std::string(key.str()) +
                                                  "\" (expected values = \"FILE\", [[case]] or [[template]] tables)");
    }
  }
  if (const toml::node* values = root.get("values")) {
    if (!values->is_string() || values->as_string()->get().empty()) {
      return reader.ErrorAt(*values, "expected values = \"FILE\" (a pipeline description, relative to the manifest)");
    }
    Expected<Pipeline> named = ReadPipeline(
        (std::filesystem::path(manifest.directory) / values->as_string()->get()).lexically_normal().string());
    if (!named) return std::unexpected(named.error());
    reader.SetValues(std::move(named->values));
  }
  const toml::node* cases = root.get("case");
  const toml::node* templates = root.get("template");
  for (const toml::node* tables : {cases, templates}) {
    if (tables && (!tables->is_array_of_tables() || tables->as_array()->empty())) {
      return reader.ErrorAt(*tables,
                            std::string("expected [[") + (tables == cases ? "case" : "template") + "]] tables");
    }
  }
  if (!cases && !templates)
    return reader.ErrorAt(SourcePosition{1, 1}, "expected at least one [[case]] or [[template]]");
  std::set<std::string> names;
  const toml::array no_tables;
  for (const toml::node& node : cases ? *cases->as_array() : no_tables) {
    Expected<Case> c = reader.ReadCase(node, CaseForm::kCase);
    if (!c) return std::unexpected(c.error());
    if (!names.insert(c->name).second) return reader.ErrorAt(c->position, "case \"" + c->name + "\" appears twice");
    manifest.cases.push_back(std::move(*c));
  }
  for (const toml::node& node : templates ? *templates->as_array() : no_tables) {
    Expected<Case> pattern = reader.ReadCase(node, CaseForm::kTemplate);
    if (!pattern) return std::unexpected(pattern.error());
    Expected<std::string> for_each =
        reader.String(*node.as_table(), "for_each", pattern->position, "template \"" + pattern->name + "\"", true);
    if (!for_each) return std::unexpected(for_each.error());
    manifest.templates.push_back(Template{std::move(*pattern), *for_each, Begin(node)});
  }
  return manifest;
}

Expected<Pipeline> ParsePipeline(std::string_view text, const std::string& path) {
  Expected<toml::table> parsed = ParseToml(text, path);
  if (!parsed) return std::unexpected(parsed.error());
  const toml::table& root = *parsed;
  ManifestReader reader(path);
  if (Expected<void> keys = reader.CheckKeys(root, kPipelineKeys, "a pipeline description", false); !keys) {
    return std::unexpected(keys.error());
  }
  Pipeline pipeline;
  pipeline.path = path;
  Expected<NamedValues> values = reader.ReadValues(root);
  if (!values) return std::unexpected(values.error());
  pipeline.values = *values;
  reader.SetValues(std::move(*values));
  Expected<std::string> description = reader.String(root, "description", {1, 1}, "a pipeline description", false);
  if (!description) return std::unexpected(description.error());
  pipeline.description = *description;
  Expected<double> timeout = reader.ReadTimeout(root, "the pipeline description", kDefaultStepTimeout_s);
  if (!timeout) return std::unexpected(timeout.error());
  pipeline.step_timeout_s = *timeout;
  Expected<std::vector<Step>> steps = reader.ReadSteps(root, {1, 1}, "the pipeline description", true);
  if (!steps) return std::unexpected(steps.error());
  pipeline.steps = std::move(*steps);
  return pipeline;
}

Expected<Pipeline> ReadPipeline(const std::string& path) {
  Expected<std::string> text = ReadText(path);
  if (!text) return std::unexpected(text.error());
  return ParsePipeline(*text, path);
}

Expected<Manifest> ReadManifest(const std::string& path) {
  Expected<std::string> text = ReadText(path);
  if (!text) return std::unexpected(text.error());
  return ParseManifest(*text, path);
}

}  // namespace valvemap::regress
