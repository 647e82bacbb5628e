// The subcommands of the valvemap tool; each lives in its own <name>_command.cc.
#pragma once

#include "common/cli.h"

namespace valvemap {

cli::Runner SetupInfoCommand(CLI::App& tool);
cli::Runner SetupZoneCommand(CLI::App& tool);

}  // namespace valvemap
