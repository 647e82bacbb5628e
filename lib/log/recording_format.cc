#include "log/recording_format.h"

#include <cstring>

namespace valvemap {
namespace {

constexpr std::string_view kMat5Header = "MATLAB 5.0 MAT-file";
constexpr std::string_view kMat73Header = "MATLAB 7.3 MAT-file";
constexpr std::string_view kHdf5Signature = "\x89HDF\r\n\x1a\n";
constexpr std::size_t kHdf5FirstUserBlock = 512;  // then 1024, 2048, ... (HDF5 file format)

std::int32_t Int32(std::string_view bytes, std::size_t at, bool big_endian) {
  std::uint32_t value = 0;
  for (std::size_t i = 0; i < 4; ++i) {
    const auto byte = static_cast<unsigned char>(bytes[at + (big_endian ? i : 3 - i)]);
    value = (value << 8) | byte;
  }
  return static_cast<std::int32_t>(value);
}

}  // namespace

std::string_view ToString(RecordingFormat format) {
  switch (format) {
    case RecordingFormat::kCsv:
      return "CSV";
    case RecordingFormat::kMat4:
      return "MAT v4";
    case RecordingFormat::kMat5:
      return "MAT v5";
    case RecordingFormat::kMat73:
      return "MAT v7.3";
    case RecordingFormat::kHdf5:
      return "HDF5";
    case RecordingFormat::kBinary:
      return "binary";
  }
  return "binary";
}

std::size_t Mat4RecordHeader::ElementBytes() const {
  constexpr std::size_t kBytes[] = {8, 4, 4, 2, 2, 1};
  return kBytes[(type / 10) % 10];
}

std::uint64_t Mat4RecordHeader::DataBytes() const {
  return static_cast<std::uint64_t>(rows) * static_cast<std::uint64_t>(columns) * ElementBytes() *
         (imaginary != 0 ? 2u : 1u);
}

Mat4RecordHeader DecodeMat4RecordHeader(std::string_view bytes) {
  if (bytes.size() < 20) return {};
  for (const bool big_endian : {false, true}) {
    Mat4RecordHeader header;
    header.big_endian = big_endian;
    header.type = Int32(bytes, 0, big_endian);
    header.rows = Int32(bytes, 4, big_endian);
    header.columns = Int32(bytes, 8, big_endian);
    header.imaginary = Int32(bytes, 12, big_endian);
    header.name_length = Int32(bytes, 16, big_endian);
    const int m = header.type / 1000, o = (header.type / 100) % 10, p = (header.type / 10) % 10, t = header.type % 10;
    header.valid = header.type >= 0 && m == (big_endian ? 1 : 0) && o == 0 && p <= 5 && t <= 2 && header.rows >= 0 &&
                   header.columns >= 0 && (header.imaginary == 0 || header.imaginary == 1) && header.name_length >= 2 &&
                   header.name_length <= 4096;
    if (header.valid) return header;
  }
  return {};
}

RecordingFormat DetectRecordingFormat(std::string_view head) {
  if (head.starts_with(kMat5Header)) return RecordingFormat::kMat5;
  if (head.starts_with(kMat73Header)) return RecordingFormat::kMat73;
  if (head.starts_with(kHdf5Signature)) return RecordingFormat::kHdf5;
  for (std::size_t at = kHdf5FirstUserBlock; at + kHdf5Signature.size() <= head.size(); at *= 2) {
    if (head.substr(at, kHdf5Signature.size()) == kHdf5Signature) return RecordingFormat::kHdf5;
  }
  const Mat4RecordHeader mat4 = DecodeMat4RecordHeader(head);
  if (mat4.valid) {
    const auto name_end = static_cast<std::size_t>(20 + mat4.name_length);
    if (name_end <= head.size() && head[name_end - 1] == '\0') return RecordingFormat::kMat4;
  }
  if (std::memchr(head.data(), '\0', head.size()) != nullptr) return RecordingFormat::kBinary;
  return RecordingFormat::kCsv;
}

}  // namespace valvemap
