#include "regress/child_process.h"

#include <fcntl.h>
#include <signal.h>
#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <chrono>
#include <cstdio>
#include <cstring>
#include <thread>

extern char** environ;

namespace valvemap::regress {
namespace {

// posix_spawn's file actions and attributes, destroyed on every path out.
struct SpawnActions {
  posix_spawn_file_actions_t actions;
  SpawnActions() { posix_spawn_file_actions_init(&actions); }
  ~SpawnActions() { posix_spawn_file_actions_destroy(&actions); }
  SpawnActions(const SpawnActions&) = delete;
  SpawnActions& operator=(const SpawnActions&) = delete;
};

}  // namespace

std::string ChildExit::Describe() const {
  if (timed_out) {
    char limit[32];
    std::snprintf(limit, sizeof limit, "%g", timeout_s);
    return std::string("no exit after the ") + limit + " s limit (killed)";
  }
  if (signalled) return "killed by signal " + std::to_string(signal) + " (" + strsignal(signal) + ")";
  return "exit code " + std::to_string(exit_code);
}

Expected<ChildExit> RunChildProcess(const std::vector<std::string>& argv, const std::string& directory,
                                    const std::string& stdout_path, const std::string& stderr_path,
                                    const std::vector<std::pair<std::string, std::string>>& environment,
                                    double timeout_s) {
  VALVEMAP_CHECK(!argv.empty());
  VALVEMAP_CHECK(timeout_s > 0.0);
  std::vector<std::string> env_strings;
  for (char** e = environ; *e != nullptr; ++e) {
    const std::string_view entry(*e);
    const bool replaced = std::any_of(environment.begin(), environment.end(),
                                      [&](const auto& kv) { return entry.starts_with(kv.first + "="); });
    if (!replaced) env_strings.emplace_back(entry);
  }
  for (const auto& [key, value] : environment) env_strings.push_back(key + "=" + value);
  std::vector<char*> envp;
  for (std::string& s : env_strings) envp.push_back(s.data());
  envp.push_back(nullptr);
  std::vector<std::string> args = argv;
  std::vector<char*> c_args;
  for (std::string& a : args) c_args.push_back(a.data());
  c_args.push_back(nullptr);

  SpawnActions spawn;
  if (posix_spawn_file_actions_addopen(&spawn.actions, STDIN_FILENO, "/dev/null", O_RDONLY, 0) != 0 ||
      posix_spawn_file_actions_addopen(&spawn.actions, STDOUT_FILENO, stdout_path.c_str(), O_WRONLY | O_CREAT | O_TRUNC,
                                       0644) != 0 ||
      posix_spawn_file_actions_addopen(&spawn.actions, STDERR_FILENO, stderr_path.c_str(), O_WRONLY | O_CREAT | O_TRUNC,
                                       0644) != 0 ||
      posix_spawn_file_actions_addchdir_np(&spawn.actions, directory.c_str()) != 0) {
    return BadInput("cannot prepare " + argv[0] + ": " + std::strerror(errno));
  }
  pid_t pid = 0;
  if (const int error = posix_spawn(&pid, args[0].c_str(), &spawn.actions, nullptr, c_args.data(), envp.data());
      error != 0) {
    return BadInput("cannot run " + argv[0] + ": " + std::strerror(error));
  }
  // Polled rather than signalled (SIGCHLD cannot be waited for per child across the runner's
  // threads); the pause grows from 1 ms to 20 ms, so short steps end promptly and long ones cost
  // nothing measurable.
  using Clock = std::chrono::steady_clock;
  const Clock::time_point deadline =
      Clock::now() + std::chrono::duration_cast<Clock::duration>(std::chrono::duration<double>(timeout_s));
  std::chrono::milliseconds pause(1);
  int status = 0;
  ChildExit exit;
  for (;;) {
    const pid_t done = waitpid(pid, &status, WNOHANG);
    if (done == pid) break;
    if (done < 0 && errno != EINTR) return BadInput("waiting for " + argv[0] + ": " + std::strerror(errno));
    if (Clock::now() >= deadline) {
      kill(pid, SIGKILL);
      while (waitpid(pid, &status, 0) < 0 && errno == EINTR) {
      }
      exit.timed_out = true;
      exit.timeout_s = timeout_s;
      exit.signalled = true;
      exit.signal = SIGKILL;
      return exit;
    }
    std::this_thread::sleep_for(pause);
    pause = std::min(pause * 2, std::chrono::milliseconds(20));
  }
  if (WIFSIGNALED(status)) {
    exit.signalled = true;
    exit.signal = WTERMSIG(status);
  } else {
    exit.exit_code = WEXITSTATUS(status);
  }
  return exit;
}

}  // namespace valvemap::regress
