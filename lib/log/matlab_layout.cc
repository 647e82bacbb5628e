#include "log/matlab_layout.h"

#include <zlib.h>

#include <cstdint>
#include <cstdio>

namespace valvemap {
namespace {

std::uint32_t Uint32(std::string_view bytes, std::size_t at, bool big_endian) {
  std::uint32_t value = 0;
  for (std::size_t i = 0; i < 4; ++i) {
    value = (value << 8) | static_cast<unsigned char>(bytes[at + (big_endian ? i : 3 - i)]);
  }
  return value;
}

// MAT v5 data types and array classes (MATLAB's "MAT-File Format", Tables 1-1 and 1-3).
constexpr std::uint32_t kMiMatrix = 14, kMiCompressed = 15;
enum MatClass : std::uint32_t {
  kCell = 1,
  kStruct = 2,
  kObject = 3,
  kSparse = 5,
  kFunction = 16,
  kOpaque = 17,
};

// One data element: a tag (type, byte count) and its bytes, or, in the small-element format,
// type and count packed in the first word and up to 4 bytes of data in the second.
struct Subelement {
  bool valid = false;
  std::uint32_t type = 0;
  std::size_t declared = 0;  // the byte count its tag gives, valid or not
  std::string_view data;
  std::size_t next = 0;  // where the following element starts (8-byte aligned)
};

// The MAT v5 structures of one file (its byte order), walked for what they promise.
class Mat5Walk {
 public:
  Mat5Walk(const std::string& source, bool big_endian) : source_(source), big_endian_(big_endian) {}

  // Checks the matrix whose payload (after its tag) is `payload`, inside top-level element
  // `element` at file byte `at`; `prefix` names its parent ("s." for a field of struct s).
  Expected<void> Matrix(std::string_view payload, std::size_t element, std::size_t at, const std::string& prefix,
                        int depth) const {
    if (payload.empty()) return {};  // an empty miMATRIX: a [] field or cell
    const std::string where = source_ + ": element " + std::to_string(element) + " at byte " + std::to_string(at);
    const auto fail = [&](const std::string& variable, const std::string& what) -> Expected<void> {
      return BadInput(where + ": variable '" + variable + "'" + what);
    };
    const Subelement flags = Read(payload, 0);
    const Subelement dims = Read(payload, flags.next);
    const Subelement name = Read(payload, dims.next);
    if (!flags.valid || flags.data.size() < 8 || !dims.valid || dims.data.size() < 8 || dims.data.size() % 4 != 0 ||
        !name.valid) {
      if (prefix.empty()) return BadInput(where + ": a malformed matrix header");
      return fail(prefix, ": a malformed matrix header");
    }
    const std::string variable = prefix + std::string(name.data);
    if (depth > kMaxMatNesting) {
      return fail(variable, ": nested deeper than " + std::to_string(kMaxMatNesting) + " cells or structs");
    }
    const std::uint32_t matrix_class = Uint32(flags.data, 0, big_endian_) & 0xFF;
    const std::uint32_t nzmax = Uint32(flags.data, 4, big_endian_);
    // The declared value count, saturated at the payload: any more is already too many.
    const std::size_t bytes = payload.size();
    std::uint64_t count = 1;
    std::string shape;
    for (std::size_t d = 0; d < dims.data.size(); d += 4) {
      const auto extent = static_cast<std::int32_t>(Uint32(dims.data, d, big_endian_));
      if (extent < 0) return fail(variable, ": a negative dimension (" + std::to_string(extent) + ")");
      if (d != 0) shape += 'x';
      shape += std::to_string(extent);
      if (extent == 0) {
        count = 0;
      } else if (count > bytes / static_cast<std::uint64_t>(extent)) {
        count = bytes + 1;
      } else {
        count *= static_cast<std::uint64_t>(extent);
      }
    }
    const std::string hold = ", its " + std::to_string(bytes) + " bytes hold at most " + std::to_string(bytes);
    if (matrix_class == kSparse) {
      if (nzmax > bytes) return fail(variable, " declares " + std::to_string(nzmax) + " nonzeros" + hold);
    }
    if (matrix_class >= kOpaque) return {};  // matio reads no values of these
    if (matrix_class != kSparse && count > bytes) return fail(variable, " declares " + shape + " values" + hold);

    std::vector<std::string> fields(1, "");
    std::size_t at_children = name.next;
    if (matrix_class == kStruct || matrix_class == kObject) {
      if (matrix_class == kObject) at_children = Read(payload, at_children).next;  // its class name
      const Subelement length = Read(payload, at_children);
      const Subelement names = Read(payload, length.next);
      if (!length.valid || length.data.size() < 4 || !names.valid) {
        return fail(variable, ": a malformed struct header");
      }
      const std::uint32_t width = Uint32(length.data, 0, big_endian_);
      const std::size_t field_count = width == 0 ? 0 : names.data.size() / width;
      if (field_count != 0 && count > bytes / field_count) {
        return fail(variable, " declares " + shape + " structs of " + std::to_string(field_count) + " fields" + hold);
      }
      fields.clear();
      for (std::size_t f = 0; f < field_count; ++f) {
        const std::string_view field = names.data.substr(f * width, width);
        fields.emplace_back(field.substr(0, field.find('\0')));
      }
      at_children = names.next;
    } else if (matrix_class != kCell && matrix_class != kFunction) {
      // Numeric or char: the real and imaginary parts follow. matio allocates a char array's
      // UTF-8 data by its declared size: each must lie inside the matrix.
      for (std::size_t at_data = at_children; bytes - at_data >= 8;) {
        const Subelement data = Read(payload, at_data);
        if (!data.valid) {
          return fail(variable, ": its data declares " + std::to_string(data.declared) + " bytes, " +
                                    std::to_string(bytes - at_data - 8) + " follow");
        }
        at_data = data.next;
      }
      return {};
    }
    for (std::uint64_t i = 0; i < count; ++i) {
      for (const std::string& field : fields) {
        const std::string child = matrix_class == kCell || matrix_class == kFunction
                                      ? variable + "{" + std::to_string(i + 1) + "}"
                                      : variable + (count > 1 ? "(" + std::to_string(i + 1) + ")" : "") + "." + field;
        const Subelement element_of = Read(payload, at_children);
        if (!element_of.valid || element_of.type != kMiMatrix) {
          return fail(child, ": missing (the element ends, or holds no matrix there)");
        }
        // The child's own name is empty in a cell or struct; the path names it.
        Expected<void> checked = Matrix(element_of.data, element, at, child, depth + 1);
        if (!checked) return checked;
        at_children = element_of.next;
      }
    }
    return {};
  }

  Subelement Read(std::string_view payload, std::size_t at) const {
    Subelement element;
    if (at > payload.size() || payload.size() - at < 8) return element;
    const std::uint32_t word = Uint32(payload, at, big_endian_);
    if ((word >> 16) != 0) {  // small element
      element.declared = word >> 16;
      if (element.declared > 4) return element;
      element = {true, word & 0xFFFF, element.declared, payload.substr(at + 4, element.declared), at + 8};
      return element;
    }
    element.declared = Uint32(payload, at + 4, big_endian_);
    if (element.declared > payload.size() - at - 8) return element;
    const std::size_t padded = (element.declared + 7) / 8 * 8;
    element = {true, word, element.declared, payload.substr(at + 8, element.declared),
               std::min(payload.size(), at + 8 + padded)};
    return element;
  }

 private:
  const std::string& source_;
  bool big_endian_;
};

// The bytes a compressed element (a zlib stream) inflates to, or the zlib error.
Expected<std::string> Inflate(std::string_view compressed, const std::string& where) {
  z_stream stream{};
  if (inflateInit(&stream) != Z_OK) return BadInput(where + ": zlib cannot start");
  stream.next_in = reinterpret_cast<Bytef*>(const_cast<char*>(compressed.data()));
  stream.avail_in = static_cast<uInt>(compressed.size());
  std::string out;
  int status = Z_OK;
  while (status == Z_OK) {
    char chunk[16384];
    stream.next_out = reinterpret_cast<Bytef*>(chunk);
    stream.avail_out = sizeof chunk;
    status = inflate(&stream, Z_NO_FLUSH);
    out.append(chunk, sizeof chunk - stream.avail_out);
    if (status == Z_BUF_ERROR && stream.avail_in == 0) break;  // the stream stops short
  }
  const std::string message = stream.msg != nullptr ? stream.msg : "the stream ends early";
  inflateEnd(&stream);
  if (status != Z_STREAM_END) return BadInput(where + ": a corrupt compressed element (zlib: " + message + ")");
  return out;
}

Expected<std::vector<std::size_t>> Mat4Records(const std::string& source, std::string_view bytes) {
  std::vector<std::size_t> offsets;
  std::size_t at = 0;
  while (at < bytes.size()) {
    const Mat4RecordHeader header = DecodeMat4RecordHeader(bytes.substr(at));
    if (bytes.size() - at < 20) {
      return BadInput(source + ": truncated: a partial MAT v4 record header at byte " + std::to_string(at));
    }
    if (!header.valid) {
      return BadInput(source + ": byte " + std::to_string(at) + ": not a MAT v4 record header");
    }
    const std::size_t name_at = at + 20;
    const auto name_length = static_cast<std::size_t>(header.name_length);
    if (bytes.size() - name_at < name_length) {
      return BadInput(source + ": truncated: the name of the record at byte " + std::to_string(at));
    }
    const std::string name(bytes.substr(name_at, name_length - 1).data());
    const std::uint64_t data = header.DataBytes();
    const std::size_t left = bytes.size() - name_at - name_length;
    if (data > left) {
      return BadInput(source + ": truncated: variable '" + name + "' at byte " + std::to_string(at) + " needs " +
                      std::to_string(data) + " bytes of data, " + std::to_string(left) + " follow");
    }
    offsets.push_back(at);
    at = name_at + name_length + static_cast<std::size_t>(data);
  }
  return offsets;
}

Expected<std::vector<std::size_t>> Mat5Elements(const std::string& source, std::string_view bytes) {
  constexpr std::size_t kHeaderBytes = 128;
  if (bytes.size() < kHeaderBytes) {
    return BadInput(source + ": truncated: " + std::to_string(bytes.size()) +
                    " bytes, less than the 128-byte MAT-file header");
  }
  const std::string_view endian = bytes.substr(126, 2);
  if (endian != "IM" && endian != "MI") {
    return BadInput(source + ": MAT-file header: endian indicator \"" + std::string(endian) +
                    "\" at byte 126, expected \"IM\" or \"MI\"");
  }
  const bool big_endian = endian == "MI";
  const unsigned version = big_endian
                               ? (static_cast<unsigned char>(bytes[124]) << 8) | static_cast<unsigned char>(bytes[125])
                               : (static_cast<unsigned char>(bytes[125]) << 8) | static_cast<unsigned char>(bytes[124]);
  if (version != 0x0100) {
    char text[16];
    std::snprintf(text, sizeof text, "0x%04x", version);
    return BadInput(source + ": MAT-file header: version " + text + " at byte 124, expected 0x0100");
  }
  const Mat5Walk walk(source, big_endian);
  std::vector<std::size_t> offsets;
  std::size_t at = kHeaderBytes;
  while (at < bytes.size()) {
    const std::size_t element = offsets.size() + 1;
    if (bytes.size() - at < 8) {
      return BadInput(source + ": truncated: a partial element tag at byte " + std::to_string(at));
    }
    const std::uint32_t type = Uint32(bytes, at, big_endian);
    const std::uint32_t size = Uint32(bytes, at + 4, big_endian);
    const std::string where = source + ": element " + std::to_string(element) + " at byte " + std::to_string(at);
    if (type != kMiMatrix && type != kMiCompressed) {
      return BadInput(where + ": type " + std::to_string(type) +
                      ", expected a matrix (14) or a compressed element (15)");
    }
    const std::size_t left = bytes.size() - at - 8;
    if (size > left) {
      return BadInput(source + ": truncated: element " + std::to_string(element) + " at byte " + std::to_string(at) +
                      " declares " + std::to_string(size) + " bytes, " + std::to_string(left) + " follow");
    }
    const std::string_view payload = bytes.substr(at + 8, size);
    if (type == kMiCompressed) {
      Expected<std::string> inflated = Inflate(payload, where);
      if (!inflated) return std::unexpected(inflated.error());
      const Subelement matrix = walk.Read(*inflated, 0);
      if (!matrix.valid || matrix.type != kMiMatrix) {
        return BadInput(where + ": the compressed element holds no matrix");
      }
      Expected<void> checked = walk.Matrix(matrix.data, element, at, "", 0);
      if (!checked) return std::unexpected(checked.error());
    } else {
      Expected<void> checked = walk.Matrix(payload, element, at, "", 0);
      if (!checked) return std::unexpected(checked.error());
    }
    offsets.push_back(at);
    at += 8 + size;
  }
  return offsets;
}

}  // namespace

Expected<std::vector<std::size_t>> CheckMatLayout(const std::string& source, std::string_view bytes,
                                                  RecordingFormat format) {
  return format == RecordingFormat::kMat4 ? Mat4Records(source, bytes) : Mat5Elements(source, bytes);
}

}  // namespace valvemap
