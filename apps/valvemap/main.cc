#include "common/cli.h"
#include "valvemap/commands.h"

int main(int argc, char** argv) {
  const valvemap::cli::Tool tool{
      "valvemap",
      "Valve maps from rig recordings: ingest, fit, predict, invert, "
      "zone, export, regress, pipeline, datasheet",
      {valvemap::SetupInfoCommand, valvemap::SetupZoneCommand, valvemap::SetupMapFitCommand,
       valvemap::SetupPredictCommand, valvemap::SetupInvertCommand, valvemap::SetupExportCommand,
       valvemap::SetupRegressCommand, valvemap::SetupPipelineCommand, valvemap::SetupDatasheetCommand}};
  return valvemap::cli::RunTool(tool, argc, argv);
}
