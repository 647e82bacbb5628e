#include "base/tools_directory.h"

#include <filesystem>

namespace valvemap {

std::string ToolsDirectory() {
  std::error_code error;
  const std::filesystem::path self = std::filesystem::read_symlink("/proc/self/exe", error);
  return error ? std::string() : self.parent_path().string();
}

}  // namespace valvemap
