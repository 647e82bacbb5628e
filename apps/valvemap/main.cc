#include "common/cli.h"
#include "valvemap/commands.h"

int main(int argc, char** argv) {
  const valvemap::cli::Tool tool{"valvemap",
                                 "Valve maps from rig recordings: ingest, fit, predict, invert, "
                                 "zone, export, regress",
                                 {valvemap::SetupInfoCommand, valvemap::SetupZoneCommand,
                                  valvemap::SetupMapFitCommand, valvemap::SetupPredictCommand,
                                  valvemap::SetupInvertCommand,
                                  valvemap::SetupExportCommand,
                                  valvemap::SetupRegressCommand}};
  return valvemap::cli::RunTool(tool, argc, argv);
}
