// Conventions shared by the three tools (STYLE.md, command-line tools):
//  - one binary per tool, a dispatch table of subcommands, each in its own file with an options
//    struct, a Setup... that registers it and a Run... that tests can call;
//  - help, --help, --version everywhere; an unknown subcommand suggests the real ones;
//  - results on stdout, warnings on stderr; --json for machines; -o FILE written atomically;
//  - exit codes 0 ok, 1 check failed, 2 usage, 3 bad input (ExitCode below).
#pragma once

#include <CLI/CLI.hpp>
#include <functional>
#include <iosfwd>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "base/error.h"

namespace valvemap {

// Exit codes shared by every tool (STYLE.md, command-line tools). The library describes an error
// by its Error::Kind; only the tools turn that into a number.
enum class ExitCode : int {
  kOk = 0,
  kCheckFailed = 1,  // the job ran but failed its own check (fit did not converge, ...)
  kUsage = 2,        // bad arguments
  kBadInput = 3,     // bad input data
};

ExitCode ExitCodeFor(Error::Kind kind);

}  // namespace valvemap

namespace valvemap::cli {

// What a subcommand's Run... returns: the exit code.
using Runner = std::function<int()>;

// A subcommand registers itself on `tool` and returns the function main calls if it was chosen.
using Setup = std::function<Runner(CLI::App& tool)>;

struct Tool {
  std::string name;         // "valvemap"
  std::string description;  // one line for --help
  std::vector<Setup> commands;
};

// Hidden first argument of every tool: "valvemap --parse-only fit run.csv -o model.json" parses
// the rest exactly as the tool would (subcommand, flags, values, required options) and exits 0,
// or 2 with CLI11's message, without running the command. Validators that look at the file
// system (CLI::ExistingFile and its kin) are switched off, because a command line in the docs
// may name a file that an earlier line creates. Used by tests/docs_test.cc.
inline constexpr const char* kParseOnlyFlag = "--parse-only";

// Parses argv, dispatches, maps errors to exit codes. The whole main() of every tool.
int RunTool(const Tool& tool, int argc, char** argv);

// --json and -o/--output, which every subcommand that produces a document offers.
struct OutputOptions {
  bool json = false;        // print the document on stdout instead of the table
  std::string output_path;  // write the document there (atomically)
};
void AddOutputOptions(CLI::App& command, OutputOptions& options);

// Prints "tool: message" on stderr and returns the error's exit code.
int ReportError(const std::string& tool, const Error& error);

// Delivers a finished document: writes it to options.output_path when given (atomically) and
// prints it on `out` when options.json, otherwise prints `table` (the human-readable result).
// A document with a NaN is refused (exit 1) and nothing is written.
int Deliver(const std::string& tool, const OutputOptions& options, const nlohmann::ordered_json& document,
            const std::string& table, std::ostream& out);

}  // namespace valvemap::cli
