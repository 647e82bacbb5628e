#include "common/cli.h"

#include <algorithm>
#include <iostream>

#include "base/atomic_file.h"
#include "base/json_document.h"
#include "base/provenance.h"

namespace valvemap {

ExitCode ExitCodeFor(Error::Kind kind) {
  switch (kind) {
    case Error::Kind::kUsage:
      return ExitCode::kUsage;
    case Error::Kind::kCheckFailed:
      return ExitCode::kCheckFailed;
    case Error::Kind::kBadInput:
      break;
  }
  return ExitCode::kBadInput;
}

}  // namespace valvemap

namespace valvemap::cli {
namespace {

// Levenshtein distance, for "did you mean" on an unknown subcommand.
std::size_t EditDistance(const std::string& a, const std::string& b) {
  std::vector<std::size_t> row(b.size() + 1);
  for (std::size_t j = 0; j <= b.size(); ++j) row[j] = j;
  for (std::size_t i = 1; i <= a.size(); ++i) {
    std::size_t diagonal = row[0];
    row[0] = i;
    for (std::size_t j = 1; j <= b.size(); ++j) {
      const std::size_t above = row[j];
      row[j] = std::min({row[j] + 1, row[j - 1] + 1, diagonal + (a[i - 1] == b[j - 1] ? 0 : 1)});
      diagonal = above;
    }
  }
  return row[b.size()];
}

// The validators that look at the file system: a command line shown in the docs may name files
// that an earlier line of its block creates, so a parse-only run must not ask for them.
void DeactivateFileSystemValidators(CLI::App& command) {
  for (CLI::Option* option : command.get_options()) {
    for (int index = 0;; ++index) {
      CLI::Validator* validator = nullptr;
      try {
        validator = option->get_validator(index);
      } catch (const CLI::OptionNotFound&) {
        break;
      }
      // CLI11 names these validators only by their description.
      const std::string kind = validator->get_description();
      if (kind == "FILE" || kind == "DIR" || kind == "PATH(existing)" || kind == "PATH(non-existing)") {
        validator->active(false);
      }
    }
  }
  for (CLI::App* subcommand : command.get_subcommands({})) DeactivateFileSystemValidators(*subcommand);
}

}  // namespace

int ReportError(const std::string& tool, const Error& error) {
  std::cerr << tool << ": " << error.message << "\n";
  return static_cast<int>(ExitCodeFor(error.kind));
}

void AddOutputOptions(CLI::App& command, OutputOptions& options) {
  command.add_flag("--json", options.json, "Print the result as JSON on stdout");
  command.add_option("-o,--output", options.output_path, "Write the result document (JSON) to this file, atomically");
}

int Deliver(const std::string& tool, const OutputOptions& options, const nlohmann::ordered_json& document,
            const std::string& table, std::ostream& out) {
  const Expected<std::string> text = SerializeDocument(document);
  if (!text) return ReportError(tool, text.error());
  if (!options.output_path.empty()) {
    if (Expected<void> written = WriteFileAtomically(options.output_path, *text); !written) {
      return ReportError(tool, written.error());
    }
  }
  out << (options.json ? *text : table);
  return static_cast<int>(ExitCode::kOk);
}

int RunTool(const Tool& tool, int argc, char** argv) {
  CLI::App app(tool.description, tool.name);
  app.set_version_flag("--version", std::string(tool.name) + " " + ToolkitVersion());
  app.require_subcommand(0, 1);
  std::vector<std::pair<CLI::App*, Runner>> runners;
  for (const Setup& setup : tool.commands) {
    const std::size_t before = app.get_subcommands({}).size();
    Runner runner = setup(app);
    const auto subcommands = app.get_subcommands({});
    VALVEMAP_CHECK(subcommands.size() == before + 1);
    runners.emplace_back(subcommands.back(), std::move(runner));
  }

  std::vector<std::string> names;
  for (const auto& [command, runner] : runners) names.push_back(command->get_name());

  std::vector<std::string> args(argv + 1, argv + argc);
  // "tool --parse-only ARGS": parse ARGS as the tool would and exit 0 (2 on a usage error)
  // without running the command; the docs test checks every command line shown that way.
  const bool parse_only = !args.empty() && args[0] == kParseOnlyFlag;
  if (parse_only) {
    args.erase(args.begin());
    DeactivateFileSystemValidators(app);
  }

  // "tool help [command]" is "tool [command] --help".
  if (!args.empty() && args[0] == "help") {
    args.erase(args.begin());
    args.push_back("--help");
  }
  if (!args.empty() && args[0].front() != '-' && std::find(names.begin(), names.end(), args[0]) == names.end()) {
    const auto nearest = std::min_element(names.begin(), names.end(), [&](const auto& a, const auto& b) {
      return EditDistance(args[0], a) < EditDistance(args[0], b);
    });
    std::cerr << tool.name << ": unknown subcommand '" << args[0] << "'";
    if (nearest != names.end() && EditDistance(args[0], *nearest) <= 3) {
      std::cerr << "; did you mean '" << *nearest << "'?";
    }
    std::cerr << "\nsubcommands:";
    for (const std::string& name : names) std::cerr << " " << name;
    std::cerr << "\nrun '" << tool.name << " --help' for more\n";
    return static_cast<int>(ExitCode::kUsage);
  }

  std::reverse(args.begin(), args.end());  // CLI11 takes the vector in reverse order
  try {
    app.parse(args);
  } catch (const CLI::CallForHelp& e) {
    return app.exit(e);
  } catch (const CLI::CallForVersion& e) {
    return app.exit(e);
  } catch (const CLI::ParseError& e) {
    app.exit(e);
    return static_cast<int>(ExitCode::kUsage);
  }
  if (parse_only) return static_cast<int>(ExitCode::kOk);
  for (const auto& [command, runner] : runners) {
    if (command->parsed()) return runner();
  }
  std::cout << app.help();
  return static_cast<int>(ExitCode::kOk);
}

}  // namespace valvemap::cli
