// The datasheet's one-page figure (lib/plot): flow against command (rising and falling steps,
// the flow-gain lines), flow against spool, load pressure against spool (pressure gain) and
// internal leakage against command, two by two; a panel whose test was not given is left out.
#pragma once

#include <string>

#include "base/error.h"
#include "datasheet/valve_datasheet.h"

namespace valvemap::datasheet {

// Writes the figure as a PNG at `path` (atomically, deterministic bytes).
Expected<void> WriteDatasheetFigure(const Datasheet& datasheet, const std::string& path);

}  // namespace valvemap::datasheet
