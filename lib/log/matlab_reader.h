// MATLAB MAT-files (v4, v5, v7.3, through matio) as a table of signals (log/signal_table.h).
//
// Layouts, told apart by what the variables are (one file may mix the first three):
//   - one real numeric vector per signal ("t", "x", "q"), named by the variable, their units in
//     a struct variable "units" of strings by name (units.x = 'mm');
//   - a real numeric matrix (samples x signals) with a cell array of names, or a char matrix
//     with one name per row, of as many entries as the matrix has columns; a second such list
//     named "units" gives the units;
//   - a struct of equal-length vectors (field names name the signals), its "units" field a
//     struct of strings by field name or a cell array in field order;
//   - Simulink's "Structure with time": `time` (s) and `signals(i).values` named by
//     `signals(i).label` (an n x m `values` gives m signals: "p [bar]" gives "p(1) [bar]", ...).
// A 1-row char variable or char field becomes metadata (its name the key, its text the value).
// Bad input, exact texts:
//   file: variable 'q': expected a real vector of 1441 values, got a 3x2 complex matrix
//   file: variable 's': expected a struct of equal-length vectors, got a 1x1 struct with no fields
//   file: truncated: element 2 at byte 1544 declares 11560 bytes, 5000 follow
//   file: truncated: variable 'p' at byte 16428 needs 8192 bytes of data, 100 follow
//   file: element 2 at byte 1544 cannot be read (a corrupt or unsupported element)
//   file: element 4 at byte 488: no dimensions (a corrupt element)
// and the layout's own (log/matlab_layout.h), checked before matio reads a v4 or v5 file.
//   file: MAT-file header: endian indicator "XY" at byte 126, expected "IM" or "MI"
//   file: no numeric variables (found: 'name' (a 1x4 char array))
#pragma once

#include <string>
#include <vector>

#include "base/error.h"
#include "log/recording_format.h"
#include "log/signal_table.h"

namespace valvemap {

// Reads the MAT-file at `path` (its format, kMat4, kMat5 or kMat73, from DetectRecordingFormat),
// naming it `source` in messages. Nothing is returned but the whole table or an error.
// Variables not used (a cell array that names nothing) are listed in `warnings`.
Expected<SignalTable> ReadMatlabSignals(const std::string& path, const std::string& source, RecordingFormat format,
                                        std::vector<std::string>* warnings);

}  // namespace valvemap
