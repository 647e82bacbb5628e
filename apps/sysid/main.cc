#include "common/cli.h"
#include "sysid/commands.h"

int main(int argc, char** argv) {
  const valvemap::cli::Tool tool{"sysid", "Identify the valve's primary and main stage from static and step tests",
                                 {valvemap::SetupStaticCommand, valvemap::SetupStepCommand, valvemap::SetupFitCommand, valvemap::SetupFrfCommand,
                                  valvemap::SetupDesignCommand}};
  return valvemap::cli::RunTool(tool, argc, argv);
}
