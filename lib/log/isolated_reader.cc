#include "log/isolated_reader.h"

#include <fcntl.h>
#include <poll.h>
#include <sys/resource.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cerrno>
#include <chrono>
#include <csignal>
#include <cstdint>
#include <cstring>
#include <new>
#include <optional>
#include <string_view>

#if defined(__SANITIZE_ADDRESS__)
#define VALVEMAP_SANITIZED 1
#elif defined(__has_feature)
#if __has_feature(address_sanitizer)
#define VALVEMAP_SANITIZED 1
#endif
#endif

namespace valvemap {
namespace {

// The child's reply: the reader's result and warnings, as length-prefixed fields.
class Writer {
 public:
  void Count(std::uint64_t value) { bytes_.append(reinterpret_cast<const char*>(&value), sizeof value); }
  void Text(const std::string& text) {
    Count(text.size());
    bytes_ += text;
  }
  void Values(const std::vector<double>& values) {
    Count(values.size());
    bytes_.append(reinterpret_cast<const char*>(values.data()), values.size() * sizeof(double));
  }
  const std::string& bytes() const { return bytes_; }

 private:
  std::string bytes_;
};

class Reader {
 public:
  explicit Reader(std::string_view bytes) : bytes_(bytes) {}
  bool Count(std::uint64_t* value) {
    if (bytes_.size() - at_ < sizeof *value) return false;
    std::memcpy(value, bytes_.data() + at_, sizeof *value);
    at_ += sizeof *value;
    return true;
  }
  bool Text(std::string* text) {
    std::uint64_t size = 0;
    if (!Count(&size) || bytes_.size() - at_ < size) return false;
    text->assign(bytes_.substr(at_, size));
    at_ += size;
    return true;
  }
  bool Values(std::vector<double>* values) {
    std::uint64_t count = 0;
    if (!Count(&count) || (bytes_.size() - at_) / sizeof(double) < count) return false;
    values->resize(count);
    std::memcpy(values->data(), bytes_.data() + at_, count * sizeof(double));
    at_ += count * sizeof(double);
    return true;
  }
  bool AtEnd() const { return at_ == bytes_.size(); }

 private:
  std::string_view bytes_;
  std::size_t at_ = 0;
};

std::string Encode(const Expected<SignalTable>& result, const std::vector<std::string>& warnings) {
  Writer out;
  out.Count(warnings.size());
  for (const std::string& warning : warnings) out.Text(warning);
  out.Count(result.has_value() ? 1 : 0);
  if (!result) {
    out.Count(static_cast<std::uint64_t>(result.error().kind));
    out.Text(result.error().message);
    return out.bytes();
  }
  out.Count(result->signals.size());
  for (const NamedSignal& signal : result->signals) {
    out.Text(signal.header);
    out.Text(signal.unit);
    out.Text(signal.variable);
    out.Values(signal.values);
  }
  out.Count(result->texts.size());
  for (const NamedText& text : result->texts) {
    out.Text(text.key);
    out.Text(text.text);
  }
  return out.bytes();
}

// The reply decoded, or nullopt where it is short or malformed (the child died writing it).
std::optional<Expected<SignalTable>> Decode(std::string_view bytes, std::vector<std::string>* warnings) {
  Reader in(bytes);
  std::uint64_t count = 0, ok = 0;
  std::vector<std::string> said;
  if (!in.Count(&count)) return std::nullopt;
  for (std::uint64_t i = 0; i < count; ++i) {
    if (!in.Text(&said.emplace_back())) return std::nullopt;
  }
  if (!in.Count(&ok)) return std::nullopt;
  std::optional<Expected<SignalTable>> result;
  if (ok == 0) {
    std::uint64_t kind = 0;
    Error error;
    if (!in.Count(&kind) || kind > static_cast<std::uint64_t>(Error::Kind::kCheckFailed) || !in.Text(&error.message)) {
      return std::nullopt;
    }
    error.kind = static_cast<Error::Kind>(kind);
    result = std::unexpected(std::move(error));
  } else {
    SignalTable table;
    if (!in.Count(&count)) return std::nullopt;
    for (std::uint64_t i = 0; i < count; ++i) {
      NamedSignal& signal = table.signals.emplace_back();
      if (!in.Text(&signal.header) || !in.Text(&signal.unit) || !in.Text(&signal.variable) ||
          !in.Values(&signal.values)) {
        return std::nullopt;
      }
    }
    if (!in.Count(&count)) return std::nullopt;
    for (std::uint64_t i = 0; i < count; ++i) {
      NamedText& text = table.texts.emplace_back();
      if (!in.Text(&text.key) || !in.Text(&text.text)) return std::nullopt;
    }
    result = std::move(table);
  }
  if (!in.AtEnd()) return std::nullopt;
  warnings->insert(warnings->end(), said.begin(), said.end());
  return result;
}

void WriteAll(int fd, const std::string& bytes) {
  std::size_t written = 0;
  while (written < bytes.size()) {
    const ssize_t n = ::write(fd, bytes.data() + written, bytes.size() - written);
    if (n < 0 && errno == EINTR) continue;
    if (n <= 0) return;
    written += static_cast<std::size_t>(n);
  }
}

long CpuSeconds(std::size_t file_bytes) { return kIsolatedCpuSeconds + static_cast<long>(file_bytes / 10'000'000); }

std::size_t MemoryBytes(std::size_t file_bytes) { return kIsolatedMemoryBytes + 16 * file_bytes; }

// In the forked child, before exec: only async-signal-safe calls (the parent may have threads).
[[noreturn]] void ExecChild(int reply_fd, char* const argv[], std::size_t file_bytes) {
#ifndef VALVEMAP_SANITIZED
  const rlimit memory{MemoryBytes(file_bytes), MemoryBytes(file_bytes)};
  ::setrlimit(RLIMIT_AS, &memory);
#endif
  const auto seconds = static_cast<rlim_t>(CpuSeconds(file_bytes));
  const rlimit cpu{seconds, seconds + 1};  // SIGXCPU at the soft limit, SIGKILL a second later
  ::setrlimit(RLIMIT_CPU, &cpu);
  if (::dup2(reply_fd, STDOUT_FILENO) < 0) ::_exit(126);
  ::execv(argv[0], argv);
  ::_exit(127);
}

}  // namespace

Expected<SignalTable> ReadIsolated(const std::vector<std::string>& command, std::size_t file_bytes,
                                   const std::string& failure_prefix, const std::string& library,
                                   std::vector<std::string>* warnings) {
  std::vector<char*> argv;
  for (const std::string& word : command) argv.push_back(const_cast<char*>(word.c_str()));
  argv.push_back(nullptr);
  int pipe_ends[2];
  // Close-on-exec: no other child started meanwhile holds the pipe open.
  if (::pipe2(pipe_ends, O_CLOEXEC) != 0) return BadInput(failure_prefix + ": no pipe: " + std::strerror(errno));
  const pid_t child = ::fork();
  if (child < 0) {
    ::close(pipe_ends[0]);
    ::close(pipe_ends[1]);
    return BadInput(failure_prefix + ": cannot start the reading process: " + std::strerror(errno));
  }
  if (child == 0) ExecChild(pipe_ends[1], argv.data(), file_bytes);
  ::close(pipe_ends[1]);
  // The CPU limit again as wall time: a child that waits or is starved of CPU is stopped too.
  const long seconds = CpuSeconds(file_bytes);
  const auto deadline = std::chrono::steady_clock::now() + std::chrono::seconds(seconds);
  std::string reply;
  bool late = false;
  char chunk[65536];
  for (;;) {
    const auto left =
        std::chrono::duration_cast<std::chrono::milliseconds>(deadline - std::chrono::steady_clock::now());
    pollfd ready{pipe_ends[0], POLLIN, 0};
    const int polled = left.count() > 0 ? ::poll(&ready, 1, static_cast<int>(left.count())) : 0;
    if (polled < 0 && errno == EINTR) continue;
    if (polled == 0) {
      late = true;
      ::kill(child, SIGKILL);
      break;
    }
    const ssize_t n = ::read(pipe_ends[0], chunk, sizeof chunk);
    if (n < 0 && errno == EINTR) continue;
    if (n <= 0) break;
    reply.append(chunk, static_cast<std::size_t>(n));
  }
  ::close(pipe_ends[0]);
  int status = 0;
  while (::waitpid(child, &status, 0) < 0 && errno == EINTR) {
  }
  const std::string failed = failure_prefix + ": the " + library + " failed on it (";
  if (late) return BadInput(failed + "still reading after " + std::to_string(seconds) + " s)");
  if (WIFSIGNALED(status)) {
    return BadInput(failed + "killed by signal " + std::to_string(WTERMSIG(status)) + ", " +
                    ::strsignal(WTERMSIG(status)) + ")");
  }
  if (!WIFEXITED(status) || WEXITSTATUS(status) != 0) {
    return BadInput(failed + "exit status " + std::to_string(WEXITSTATUS(status)) + ")");
  }
  std::optional<Expected<SignalTable>> result = Decode(reply, warnings);
  if (!result) return BadInput(failed + "an incomplete reply)");
  return std::move(*result);
}

[[noreturn]] void ReplyToParent(const std::function<Expected<SignalTable>(std::vector<std::string>*)>& read,
                                std::size_t file_bytes, const std::string& failure_prefix) {
  const int reply_fd = ::dup(STDOUT_FILENO);
  ::dup2(STDERR_FILENO, STDOUT_FILENO);
  std::vector<std::string> warnings;
  std::string reply;
  try {
    reply = Encode(read(&warnings), warnings);
  } catch (const std::bad_alloc&) {
    reply = Encode(BadInput(failure_prefix + ": it needs more memory than the reader allows (" +
                            std::to_string(MemoryBytes(file_bytes) >> 20) + " MiB)"),
                   {});
  }
  WriteAll(reply_fd, reply);
  ::close(reply_fd);
  ::_exit(0);
}

}  // namespace valvemap
