// SHA-256 of files and byte strings (OpenSSL EVP), for the provenance of every output.
#pragma once

#include <string>
#include <string_view>

#include "base/error.h"

namespace valvemap {

// Lower-case hex SHA-256 (64 characters) of `bytes`.
std::string Sha256Hex(std::string_view bytes);

// Lower-case hex SHA-256 of the file at `path`; kBadInput error when it cannot be read.
Expected<std::string> Sha256HexOfFile(const std::string& path);

}  // namespace valvemap
