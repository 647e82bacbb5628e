// A CSV recording large enough that the reader parses it in two halves on two threads (over
// 1 MiB of rows): header "t [s],x [mm]" on line 1, then row k (0-based) on line k + 2 as
// "ttttttt,xxxxxxx" with t = k s and x = 2k mm, every row 16 bytes, so row k starts at byte
// 13 + 16 k. Tests edit rows in place to plant blank lines, comments and errors.
#pragma once

#include <cstdio>
#include <string>

namespace valvemap::testing {

inline constexpr std::size_t kLargeRows = 100000;  // 1.6 MB of rows
inline constexpr std::size_t kLargeHeaderBytes = 13;
inline constexpr std::size_t kLargeRowBytes = 16;

inline std::string LargeRecording() {
  std::string text = "t [s],x [mm]\n";
  char row[32];
  for (std::size_t k = 0; k < kLargeRows; ++k) {
    std::snprintf(row, sizeof row, "%07zu,%07zu\n", k, 2 * k);
    text += row;
  }
  return text;
}

// Row k's 15 characters (without its newline) replaced by `content` (exactly 15 characters).
inline void SetLargeRow(std::string* text, std::size_t k, const std::string& content) {
  text->replace(kLargeHeaderBytes + kLargeRowBytes * k, kLargeRowBytes - 1, content);
}

}  // namespace valvemap::testing
