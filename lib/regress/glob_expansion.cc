#include "regress/glob_expansion.h"

#include <glob.h>

#include <algorithm>

namespace valvemap::regress {

std::string ReplaceAll(std::string text, const std::string& from, const std::string& to) {
  for (std::size_t at = text.find(from); at != std::string::npos; at = text.find(from, at + to.size())) {
    text.replace(at, from.size(), to);
  }
  return text;
}

bool IsGlobPattern(const std::string& text) { return text.find_first_of("*?[") != std::string::npos; }

std::vector<std::string> SortedGlob(const std::string& pattern) {
  glob_t matches{};
  const int status = glob(pattern.c_str(), 0, nullptr, &matches);
  std::vector<std::string> paths(matches.gl_pathv, matches.gl_pathv + (status == 0 ? matches.gl_pathc : 0));
  globfree(&matches);
  std::sort(paths.begin(), paths.end());  // byte order, whatever the locale's collation
  return paths;
}

}  // namespace valvemap::regress
