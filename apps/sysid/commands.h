// The subcommands of the sysid tool; each lives in its own <name>_command.cc.
#pragma once

#include "common/cli.h"

namespace valvemap {

cli::Runner SetupStaticCommand(CLI::App& tool);
cli::Runner SetupStepCommand(CLI::App& tool);
cli::Runner SetupFitCommand(CLI::App& tool);
cli::Runner SetupFrfCommand(CLI::App& tool);
cli::Runner SetupDesignCommand(CLI::App& tool);
cli::Runner SetupKinematicsFitCommand(CLI::App& tool);

}  // namespace valvemap
