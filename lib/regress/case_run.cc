#include "regress/case_run.h"

#include <algorithm>
#include <chrono>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "regress/child_process.h"
#include "regress/glob_expansion.h"

namespace valvemap::regress {
namespace {

namespace fs = std::filesystem;

// The last lines of a step's stderr kept in a failure message.
constexpr std::size_t kStderrTailLines = 4;
constexpr std::size_t kStderrTailLineChars = 300;

std::optional<std::string> ReadText(const fs::path& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) return std::nullopt;
  std::ostringstream text;
  text << in.rdbuf();
  return text.str();
}

std::string StderrTail(const fs::path& path) {
  const std::optional<std::string> text = ReadText(path);
  if (!text) return "";
  std::vector<std::string> lines;
  std::istringstream in(*text);
  for (std::string line; std::getline(in, line);) {
    if (line.empty()) continue;
    if (line.size() > kStderrTailLineChars) line = line.substr(0, kStderrTailLineChars) + "...";
    lines.push_back(line);
  }
  const std::size_t first = lines.size() > kStderrTailLines ? lines.size() - kStderrTailLines : 0;
  std::string tail;
  for (std::size_t i = first; i < lines.size(); ++i) tail += (tail.empty() ? "" : " | ") + lines[i];
  return tail;
}

std::string CommandName(const std::vector<std::string>& args) {
  return args.size() > 1 ? args[0] + " " + args[1] : args[0];
}

}  // namespace

bool CaseResult::pass() const {
  return steps_ok && std::all_of(outcomes.begin(), outcomes.end(), [](const CheckOutcome& o) { return o.pass; });
}

std::expected<std::vector<std::string>, std::string> ExpandArguments(const std::vector<std::string>& args,
                                                                     const std::string& data_dir,
                                                                     const std::string& work_dir) {
  std::vector<std::string> expanded;
  for (const std::string& arg : args) {
    const std::string text = ReplaceAll(ReplaceAll(arg, "{data}", data_dir), "{work}", work_dir);
    if (!IsGlobPattern(text)) {
      expanded.push_back(text);
      continue;
    }
    const std::vector<std::string> files = SortedGlob(text);
    if (files.empty()) return std::unexpected("no file matches \"" + text + "\"");
    expanded.insert(expanded.end(), files.begin(), files.end());
  }
  return expanded;
}

std::string StepStdoutFile(const Step& step, std::size_t index) {
  return step.stdout_file.empty() ? "step" + std::to_string(index + 1) + ".stdout" : step.stdout_file;
}

std::expected<void, std::string> RunStep(const Step& step, std::size_t index, const CaseEnvironment& environment,
                                         double timeout_s) {
  const fs::path work(environment.work_dir);
  const std::string label = "step " + std::to_string(index + 1) + " (" + CommandName(step.args) + ")";
  auto args = ExpandArguments(step.args, environment.data_dir, work.string());
  if (!args) return std::unexpected(label + ": " + args.error());
  (*args)[0] = (fs::path(environment.tools_dir) / (*args)[0]).string();
  const fs::path out = work / StepStdoutFile(step, index);
  const fs::path err = work / ("step" + std::to_string(index + 1) + ".stderr");
  Expected<ChildExit> exit =
      RunChildProcess(*args, work.string(), out.string(), err.string(), environment.environment, timeout_s);
  if (!exit) return std::unexpected(label + ": " + exit.error().message);
  if (!exit->ok()) {
    const std::string tail = StderrTail(err);
    return std::unexpected(label + " failed with " + exit->Describe() + (tail.empty() ? "" : ": " + tail));
  }
  return {};
}

CaseResult RunCase(const Case& c, const CaseEnvironment& environment) {
  const auto start = std::chrono::steady_clock::now();
  CaseResult result;
  result.name = c.name;
  const auto done = [&]() -> CaseResult& {
    result.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    return result;
  };
  const std::string prefix = "case \"" + c.name + "\": ";
  const fs::path work(environment.work_dir);
  std::error_code error;
  fs::remove_all(work, error);
  if (!fs::create_directories(work, error) && error) {
    result.message = prefix + "cannot create the work directory " + work.string() + ": " + error.message();
    return done();
  }
  for (std::size_t i = 0; i < c.steps.size(); ++i) {
    if (auto ran = RunStep(c.steps[i], i, environment, c.step_timeout_s); !ran) {
      result.message = prefix + ran.error();
      return done();
    }
  }
  result.steps_ok = true;
  std::string failures;
  for (const Check& check : c.checks) {
    const std::optional<std::string> text = ReadText(work / check.document);
    CheckOutcome outcome;
    if (!text) {
      outcome.message = "figure \"" + check.figure + "\": " + check.document + " was not written";
    } else {
      std::optional<nlohmann::json> expected_zone;
      if (check.kind == ToleranceKind::kZoneIou) {
        if (const auto zone_text = ReadText(fs::path(environment.manifest_dir) / check.expected_text)) {
          nlohmann::json parsed = nlohmann::json::parse(*zone_text, nullptr, false);
          if (!parsed.is_discarded()) expected_zone = std::move(parsed);
        }
      }
      outcome = EvaluateCheck(check, *text, expected_zone ? &*expected_zone : nullptr);
    }
    if (!outcome.pass) failures += (failures.empty() ? "" : "; ") + outcome.message;
    result.outcomes.push_back(std::move(outcome));
  }
  if (!failures.empty()) result.message = prefix + failures;
  return done();
}

}  // namespace valvemap::regress
