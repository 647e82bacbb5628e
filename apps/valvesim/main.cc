#include "common/cli.h"
#include "valvesim/commands.h"

int main(int argc, char** argv) {
  const valvemap::cli::Tool tool{
      "valvesim",
      "Virtual test rig of the source thesis: simulated valve, load and instruments writing rig logs",
      {valvemap::SetupStaticFlowCommand, valvemap::SetupLowFlowCommand, valvemap::SetupPrimaryStaticCommand,
       valvemap::SetupPrimaryStepCommand, valvemap::SetupPrimaryRampCommand, valvemap::SetupMainStepCommand,
       valvemap::SetupSinusoidCommand, valvemap::SetupKinematicsCommand, valvemap::SetupFleetCommand,
       valvemap::SetupFreqResponseCommand, valvemap::SetupFlowTriangleCommand, valvemap::SetupPressureGainCommand,
       valvemap::SetupInternalLeakageCommand, valvemap::SetupRigCommand, valvemap::SetupMrcStepCommand,
       valvemap::SetupLffcCommand, valvemap::SetupScoreLffcCommand, valvemap::SetupScoreStepCommand}};
  return valvemap::cli::RunTool(tool, argc, argv);
}
