// The subcommands of the valvemap tool; each lives in its own <name>_command.cc.
#pragma once

#include "common/cli.h"

namespace valvemap {

cli::Runner SetupInfoCommand(CLI::App& tool);
cli::Runner SetupZoneCommand(CLI::App& tool);
// Named MapFit: apps/sysid has its own SetupFitCommand in this namespace.
cli::Runner SetupMapFitCommand(CLI::App& tool);
cli::Runner SetupPredictCommand(CLI::App& tool);
cli::Runner SetupInvertCommand(CLI::App& tool);
cli::Runner SetupExportCommand(CLI::App& tool);
cli::Runner SetupRegressCommand(CLI::App& tool);
cli::Runner SetupPipelineCommand(CLI::App& tool);
cli::Runner SetupDatasheetCommand(CLI::App& tool);

}  // namespace valvemap
