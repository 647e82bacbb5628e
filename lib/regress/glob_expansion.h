// How a manifest's words become paths: placeholders replaced by their values, then glob
// patterns expanded in sorted (byte) order, so that a case's arguments and a template's
// matches do not depend on the file system's listing order or the locale's collation.
#pragma once

#include <string>
#include <vector>

namespace valvemap::regress {

// `text` with every occurrence of `from` replaced by `to` (left to right, replacements not
// rescanned).
std::string ReplaceAll(std::string text, const std::string& from, const std::string& to);

// True when `text` holds a glob character (* ? or [).
bool IsGlobPattern(const std::string& text);

// The paths matching the glob(3) `pattern`, in byte order; empty when nothing matches. A
// pattern ending in '/' matches directories only, each returned with its trailing '/'.
std::vector<std::string> SortedGlob(const std::string& pattern);

}  // namespace valvemap::regress
