// A lot of valve folders in a temporary directory and a template manifest over them, for the
// template, merge and summary tests: each valve's one figure ("x", in m) is given, so every
// verdict is known in advance.
#pragma once

#include <unistd.h>

#include <filesystem>
#include <map>
#include <string>
#include <vector>

#include "regress/check.h"
#include "regress/manifest.h"
#include "regress/manifest_template.h"
#include "regress/regression.h"

namespace valvemap::regress::testing {

class FleetLotFixture {
 public:
  // Folders `names` made in the given order under a fresh directory's valves/.
  explicit FleetLotFixture(const std::vector<std::string>& names) {
    std::string pattern = (std::filesystem::temp_directory_path() / "fleet-lot-XXXXXX").string();
    directory_ = mkdtemp(pattern.data());
    for (const std::string& name : names) std::filesystem::create_directories(directory_ + "/valves/" + name);
  }
  ~FleetLotFixture() { std::filesystem::remove_all(directory_); }
  FleetLotFixture(const FleetLotFixture&) = delete;
  FleetLotFixture& operator=(const FleetLotFixture&) = delete;

  const std::string& directory() const { return directory_; }

  // A manifest of one template over the folders, checking x within [min_x, max_x] m.
  static std::string TemplateText(double min_x = 0.0, double max_x = 10.0) {
    return "[[template]]\n"
           "for_each = \"{data}/valves/*/\"\n"
           "description = \"valve {name}\"\n"
           "steps = [[\"valvemap\", \"fit\", \"{path}static-flow_*.csv\", \"-o\", \"{name}.json\"]]\n"
           "  [[template.check]]\n"
           "  figure = \"x\"\n"
           "  document = \"{name}.json\"\n"
           "  pointer = \"/x\"\n"
           "  unit = \"m\"\n"
           "  min = " +
           std::to_string(min_x) +
           "\n"
           "  max = " +
           std::to_string(max_x) + "\n";
  }

  // The manifest parsed as `path` and expanded over this lot.
  Manifest Expanded(const std::string& text, const std::string& path = "fleet.toml") const {
    Expected<Manifest> manifest = ParseManifest(text, path);
    if (!manifest) throw std::runtime_error(manifest.error().message);
    if (Expected<void> expanded = ExpandTemplates(*manifest, directory_); !expanded) {
      throw std::runtime_error(expanded.error().message);
    }
    return *manifest;
  }

 private:
  std::string directory_;
};

// The run of `manifest`'s `cases` (all when empty) as if each valve's document held
// {"x": measured[name]}: checks evaluated, no tool run.
inline RegressionResult RunWithFigures(const Manifest& manifest, const std::map<std::string, double>& measured,
                                       const Shard& shard = {}) {
  RegressionOptions options;
  options.shard = shard;
  RegressionResult run;
  run.cases = SelectCases(manifest, options);
  for (const Case* c : run.cases) {
    CaseResult result;
    result.name = c->name;
    result.steps_ok = true;
    const std::string document = "{\"x\": " + std::to_string(measured.at(c->name)) + "}";
    std::string failed;
    for (const Check& check : c->checks) {
      result.outcomes.push_back(EvaluateCheck(check, document, nullptr));
      if (!result.outcomes.back().pass) failed += (failed.empty() ? "" : "; ") + result.outcomes.back().message;
    }
    result.message = failed.empty() ? "" : "case \"" + c->name + "\": " + failed;
    run.results.push_back(std::move(result));
  }
  return run;
}

}  // namespace valvemap::regress::testing
