// Running one tool invocation of a regression step as a child process (posix_spawn): isolated
// from the runner and from the other cases, so cases run truly in parallel.
#pragma once

#include <string>
#include <utility>
#include <vector>

#include "base/error.h"

namespace valvemap::regress {

struct ChildExit {
  int exit_code = 0;  // the child's exit status (valid when !signalled)
  bool signalled = false;
  int signal = 0;          // the signal that ended it
  bool timed_out = false;  // killed (SIGKILL) by the runner after the time limit
  double timeout_s = 0.0;  // that limit, for the message
  bool ok() const { return !signalled && exit_code == 0; }
  // "exit code 3" | "killed by signal 11 (Segmentation fault)" | "no exit after the 600 s limit (killed)"
  std::string Describe() const;
};

// Runs `argv` (argv[0] an absolute path to the executable, not searched in PATH) in `directory`
// with stdin from /dev/null, stdout to `stdout_path` and stderr to `stderr_path` (created or
// truncated), the environment of this process with `environment` added or replaced, and waits
// for it at most `timeout_s` seconds (wall clock), after which it is killed (SIGKILL), so a hung
// tool cannot stall a CI run. kBadInput when it cannot be started (e.g. "cannot run /x/valvemap:
// No such file ..."). Precondition: timeout_s > 0.
Expected<ChildExit> RunChildProcess(const std::vector<std::string>& argv, const std::string& directory,
                                    const std::string& stdout_path, const std::string& stderr_path,
                                    const std::vector<std::pair<std::string, std::string>>& environment,
                                    double timeout_s);

}  // namespace valvemap::regress
