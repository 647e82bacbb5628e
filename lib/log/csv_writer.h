// Writing recordings in the format log/csv_reader.h reads (valvesim, predict output).
#pragma once

#include <string>
#include <utility>
#include <vector>

#include "base/error.h"

namespace valvemap {

// One output column: a header name, the unit it is written in, and the samples in SI.
struct OutputColumn {
  std::string name;            // e.g. "x"
  std::string unit;            // a symbol ParseUnit accepts, e.g. "mm"; empty for none
  std::vector<double> values;  // SI
  int significant_digits = 9;  // printed with %.*g after conversion to `unit`
};

// Formats a recording: "# key: value" metadata lines in the given order, then the header
// "name [unit],..." and one row per sample, ',' delimited, '\n' line ends. Byte-for-byte
// deterministic. All columns must have the same length (programmer error otherwise).
std::string FormatRecording(const std::vector<std::pair<std::string, std::string>>& metadata,
                            const std::vector<OutputColumn>& columns);

// FormatRecording written atomically to `path`.
Expected<void> WriteRecording(const std::string& path, const std::vector<std::pair<std::string, std::string>>& metadata,
                              const std::vector<OutputColumn>& columns);

}  // namespace valvemap
