#include "common/cli.h"
#include "sysid/commands.h"

int main(int argc, char** argv) {
  const valvemap::cli::Tool tool{
      "sysid",
      "Identify the valve's primary and main stage from static, step and frequency-response tests, and the arm's "
      "kinematics",
      {valvemap::SetupStaticCommand, valvemap::SetupStepCommand, valvemap::SetupFitCommand, valvemap::SetupFrfCommand,
       valvemap::SetupDesignCommand, valvemap::SetupKinematicsFitCommand}};
  return valvemap::cli::RunTool(tool, argc, argv);
}
