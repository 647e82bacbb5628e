// The element layout of a MAT v4 or v5 file, checked before matio reads it.
//
// matio trusts a file's dimensions: it allocates what a variable's header promises before it
// reads the data behind it, so a corrupt header asks for gigabytes (a 8x33554432 double matrix
// in a 100-byte element) and a truncated file reads as whatever matio makes of it. This walk
// bounds every promise by the bytes that carry it, so matio is only handed files whose every
// allocation is at most a small multiple of the file (or of a compressed element's inflated
// size, which zlib bounds at 1032 times the compressed bytes):
//   - every top-level element (v5) or record (v4) lies inside the file;
//   - in v5, every matrix, at any depth of cells and structs (compressed elements inflated
//     first), stores at least one byte per value it declares (a cell or struct one element
//     header per cell or field), and a sparse matrix its nzmax;
//   - every data element of a matrix (real and imaginary parts, a char array's text) lies
//     inside it: matio allocates a UTF-8 char array by its declared byte count;
//   - cells and structs nest at most kMaxMatNesting deep.
// Bad input, exact texts (the element numbered from 1, bytes from the file's start):
//   file: truncated: element 2 at byte 1544 declares 11560 bytes, 5000 follow
//   file: truncated: variable 'p' at byte 16428 needs 8192 bytes of data, 100 follow
//   file: element 3 at byte 480: variable 'q' declares 8x33554432 values, its 112 bytes hold at most 112
//   file: element 1 at byte 128: a corrupt compressed element (zlib: invalid distance too far back)
//   file: element 1 at byte 128: variable 's.c{2}': a malformed matrix header
//   file: element 2 at byte 440: variable '': its data declares 1730181137 bytes, 24 follow
#pragma once

#include <cstddef>
#include <string>
#include <string_view>
#include <vector>

#include "base/error.h"
#include "log/recording_format.h"

namespace valvemap {

inline constexpr int kMaxMatNesting = 64;

// The byte offset of every top-level element (v5) or record (v4) of `bytes`, a MAT-file of
// `format` (kMat4 or kMat5) named `source` in messages, once the whole layout is checked.
Expected<std::vector<std::size_t>> CheckMatLayout(const std::string& source, std::string_view bytes,
                                                  RecordingFormat format);

}  // namespace valvemap
