// Running one tool invocation of a regression step as a child process (posix_spawn): isolated
// from the runner and from the other cases, so cases run truly in parallel.
#pragma once

#include <string>
#include <utility>
#include <vector>

#include "base/error.h"

namespace valvemap::regress {

struct ChildExit {
  int exit_code = 0;   // the child's exit status (valid when !signalled)
  bool signalled = false;
  int signal = 0;      // the signal that ended it
  bool ok() const { return !signalled && exit_code == 0; }
  std::string Describe() const;  // "exit code 3" | "killed by signal 11 (Segmentation fault)"
};

// Runs `argv` (argv[0] an absolute path to the executable, not searched in PATH) in `directory`
// with stdin from /dev/null, stdout to `stdout_path` and stderr to `stderr_path` (created or
// truncated), the environment of this process with `environment` added or replaced, and waits
// for it. kBadInput when it cannot be started (e.g. "cannot run /x/valvemap: No such file ...").
Expected<ChildExit> RunChildProcess(const std::vector<std::string>& argv, const std::string& directory,
                                    const std::string& stdout_path, const std::string& stderr_path,
                                    const std::vector<std::pair<std::string, std::string>>& environment);

}  // namespace valvemap::regress
