#include "base/atomic_file.h"

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cerrno>
#include <cstdio>
#include <cstring>
#include <filesystem>

namespace valvemap {

Expected<void> WriteFileAtomically(const std::string& path, std::string_view content) {
  const std::filesystem::path target(path);
  std::filesystem::path folder = target.parent_path();
  if (folder.empty()) folder = ".";
  // Appended piecewise: g++ 12 warns falsely (-Wrestrict) on the chained operator+ here.
  std::string name = ".";
  name += target.filename().string();
  name += ".tmpXXXXXX";
  std::string temp = (folder / name).string();
  const int fd = mkstemp(temp.data());
  if (fd < 0) return BadInput("cannot write " + path + ": " + std::strerror(errno));

  const char* data = content.data();
  std::size_t left = content.size();
  while (left > 0) {
    const ssize_t n = write(fd, data, left);
    if (n < 0) {
      if (errno == EINTR) continue;
      const std::string reason = std::strerror(errno);
      close(fd);
      unlink(temp.c_str());
      return BadInput("cannot write " + path + ": " + reason);
    }
    data += n;
    left -= static_cast<std::size_t>(n);
  }
  // mkstemp creates 0600; outputs are ordinary files a user shares.
  fchmod(fd, 0644);
  if (fsync(fd) != 0 || close(fd) != 0) {
    const std::string reason = std::strerror(errno);
    unlink(temp.c_str());
    return BadInput("cannot write " + path + ": " + reason);
  }
  if (std::rename(temp.c_str(), path.c_str()) != 0) {
    const std::string reason = std::strerror(errno);
    unlink(temp.c_str());
    return BadInput("cannot write " + path + ": " + reason);
  }
  return {};
}

}  // namespace valvemap
