#include "regress/manifest_template.h"

#include <filesystem>
#include <set>

#include "regress/glob_expansion.h"

namespace valvemap::regress {
namespace {

// {name} of a match: a folder's own name, a file's name without its extension.
std::string MatchName(const std::string& match) {
  const std::filesystem::path path(match);
  if (match.ends_with('/')) return path.parent_path().filename().string();
  return path.stem().string();
}

std::string Substituted(const std::string& text, const std::string& name, const std::string& path) {
  return ReplaceAll(ReplaceAll(text, "{name}", name), "{path}", path);
}

Case Instantiate(const Case& pattern, const std::string& name, const std::string& path) {
  Case c = pattern;
  c.name = Substituted(pattern.name, name, path);
  c.description = Substituted(pattern.description, name, path);
  for (Step& step : c.steps) {
    for (std::string& arg : step.args) arg = Substituted(arg, name, path);
    step.stdout_file = Substituted(step.stdout_file, name, path);
  }
  for (Check& check : c.checks) {
    check.document = Substituted(check.document, name, path);
    check.pointer = Substituted(check.pointer, name, path);
  }
  return c;
}

}  // namespace

Expected<void> ExpandTemplates(Manifest& manifest, const std::string& data_dir) {
  std::set<std::string> names;
  for (const Case& c : manifest.cases) names.insert(c.name);
  for (const Template& t : manifest.templates) {
    const std::string pattern = ReplaceAll(t.for_each, "{data}", data_dir);
    const std::vector<std::string> matches = IsGlobPattern(pattern)             ? SortedGlob(pattern)
                                             : std::filesystem::exists(pattern) ? std::vector{pattern}
                                                                                : std::vector<std::string>{};
    if (matches.empty()) {
      return BadInputAt(manifest.path, t.position.line, t.position.column,
                        "for_each \"" + t.for_each + "\" matches nothing in " + data_dir);
    }
    for (const std::string& match : matches) {
      Case c = Instantiate(t.pattern, MatchName(match), match);
      if (!IsCaseName(c.name)) {
        return BadInputAt(manifest.path, t.position.line, t.position.column,
                          "template for \"" + match + "\": " + CaseNameExpected(c.name));
      }
      if (!names.insert(c.name).second) {
        return BadInputAt(manifest.path, t.position.line, t.position.column,
                          "template for \"" + match + "\": case \"" + c.name + "\" appears twice");
      }
      c.position = t.position;
      manifest.cases.push_back(std::move(c));
    }
  }
  manifest.templates.clear();
  return {};
}

}  // namespace valvemap::regress
