// A third-party file parser run in a child process, so that its failures on a corrupt file
// are bad input, not the tool's crash.
//
// Why: Debian 12's HDF5 (1.10.8), which reads HDF5 and MAT v7.3 files (through matio), is not
// memory-safe on corrupt input. Fuzzing the recording reader (fuzz/recording_bytes_fuzzer.cc)
// found, within minutes, heap-buffer overflows and segmentation faults inside libhdf5 and
// allocations of 10-1000 GB from corrupt dimensions inside libmatio's v7.3 path: nothing the
// reader can check before the library has parsed the file. A batch regression over a day's
// recordings must survive one bad file, and say which it was.
//
// The child is a program of its own, valvemap-read (apps/valvemap-read), installed beside the
// tools (base/tools_directory.h): fork and exec, so the tools themselves load neither matio nor
// libhdf5 (and the 32 shared libraries they bring: curl, TLS, Kerberos, LDAP), which every
// command would otherwise pay for at start-up; MAT v4 and v5 files (matio, bounded by
// log/matlab_layout.h) take the same way for that reason. It reads, and sends the table (or the reader's
// own error) back through its standard output, a pipe. It runs with its address space bounded
// (kIsolatedMemoryBytes plus 16 times the file, outside sanitizer builds, whose shadow memory an
// address-space limit would forbid) and its CPU time bounded (kIsolatedCpuSeconds plus one
// second per 10 MB; the same again as wall time, after which the parent kills it). A child that
// dies, runs out of memory or time, or sends a short reply gives, exact text:
//   file: cannot be read as HDF5: the HDF5 library failed on it (killed by signal 11, Segmentation fault)
//   file: cannot be read as MAT v7.3: the HDF5 library failed on it (exit status 1)
//   file: cannot be read as HDF5: the HDF5 library failed on it (still reading after 20 s)
#pragma once

#include <cstddef>
#include <functional>
#include <string>
#include <vector>

#include "base/error.h"
#include "log/signal_table.h"

namespace valvemap {

inline constexpr std::size_t kIsolatedMemoryBytes = std::size_t{4} << 30;  // 4 GiB
inline constexpr long kIsolatedCpuSeconds = 20;

// Runs `command` (the program's path, then its arguments) in a child process and returns the
// table it replied with (ReplyToParent), its warnings appended to `warnings`. `file_bytes`
// sizes the limits; `failure_prefix` ("file: cannot be read as HDF5") begins the message of a
// child that did not answer, `library` ("HDF5 library") names what failed.
Expected<SignalTable> ReadIsolated(const std::vector<std::string>& command, std::size_t file_bytes,
                                   const std::string& failure_prefix, const std::string& library,
                                   std::vector<std::string>* warnings);

// The child's side: runs `read` and writes its result and warnings to standard output for
// ReadIsolated; anything a library prints there goes to standard error instead. A read that
// runs out of memory (the limit `file_bytes` sized) replies with `failure_prefix` and "it needs
// more memory than the reader allows (4112 MiB)". Then ends the process at once (_exit(0)):
// a library's state left by a corrupt file is not torn down, nor reported as a leak by a
// sanitizer build, which would turn a reply into a failure.
[[noreturn]] void ReplyToParent(const std::function<Expected<SignalTable>(std::vector<std::string>*)>& read,
                                std::size_t file_bytes, const std::string& failure_prefix);

}  // namespace valvemap
