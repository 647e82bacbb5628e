// Which reader a recording file needs, decided from its bytes, never from its name.
#pragma once

#include <cstddef>
#include <cstdint>
#include <string_view>

namespace valvemap {

enum class RecordingFormat {
  kCsv,     // text
  kMat4,    // MAT v4: no header; records of five int32 (type, mrows, ncols, imagf, namlen)
  kMat5,    // 128-byte text header "MATLAB 5.0 MAT-file", then tagged data elements
  kMat73,   // "MATLAB 7.3 MAT-file" header in the 512-byte user block of an HDF5 file
  kHdf5,    // the HDF5 signature at byte 0, 512, 1024, 2048, ...
  kBinary,  // none of these and not text (a NUL byte): read by nobody
};

std::string_view ToString(RecordingFormat format);  // "CSV", "MAT v4", ..., "binary"

// Bytes DetectRecordingFormat looks at: HDF5 user blocks of up to 32 KiB are found.
constexpr std::size_t kFormatProbeBytes = 32768 + 8;

// The format of a file whose first bytes are `head` (kFormatProbeBytes or the whole file, if
// shorter). MAT v4 has no magic: it is taken when the first record's header is consistent (a
// type code MOPT with M 0 read little-endian or 1 read big-endian, O 0, P 0..5, T 0..2; imagf 0
// or 1; a name that ends in NUL where namlen says); otherwise a NUL byte makes it binary.
RecordingFormat DetectRecordingFormat(std::string_view head);

// MAT v4 record header, decoded in the byte order its type code says; nullopt-like `valid`
// false when `bytes` (at least 20) do not start a record.
struct Mat4RecordHeader {
  bool valid = false;
  bool big_endian = false;
  std::int32_t type = 0;  // MOPT
  std::int32_t rows = 0;
  std::int32_t columns = 0;
  std::int32_t imaginary = 0;
  std::int32_t name_length = 0;  // with its NUL

  // Bytes of one element: P 0 double 8, 1 single 4, 2 int32 4, 3 int16 2, 4 uint16 2, 5 uint8 1.
  std::size_t ElementBytes() const;
  // Bytes of data after the name: rows x columns elements, twice for complex.
  std::uint64_t DataBytes() const;
};
Mat4RecordHeader DecodeMat4RecordHeader(std::string_view bytes);

}  // namespace valvemap
