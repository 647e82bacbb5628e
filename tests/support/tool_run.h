// Test helper: a tool run as its main() runs it (cli::RunTool), on an argument list.
#pragma once

#include <iostream>
#include <sstream>
#include <string>
#include <vector>

#include "common/cli.h"

namespace valvemap::testing {

// Runs `tool` on `args` (the tool's name is put in front, as argv[0]) and returns its exit code.
// When `printed` is given, what the tool wrote on std::cout is captured into it.
inline int RunToolOn(const cli::Tool& tool, std::vector<std::string> args, std::string* printed = nullptr) {
  args.insert(args.begin(), tool.name);
  std::vector<char*> argv;
  for (std::string& arg : args) argv.push_back(arg.data());
  std::ostringstream captured;
  std::streambuf* saved = printed != nullptr ? std::cout.rdbuf(captured.rdbuf()) : nullptr;
  const int code = cli::RunTool(tool, static_cast<int>(argv.size()), argv.data());
  if (printed != nullptr) {
    std::cout.rdbuf(saved);
    *printed = captured.str();
  }
  return code;
}

}  // namespace valvemap::testing
