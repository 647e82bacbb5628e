// valvesim subcommands: the thesis's rig procedures (lib/sim/procedures.h), one file each, plus
// `rig` (print the default rig description). Each has an options struct, a Setup...Command that
// registers it and a SimulatedRun... that tests call.
#pragma once

#include <iosfwd>
#include <string>

#include "common/cli.h"
#include "common/ingest_options.h"
#include "proof/lffc_drift.h"
#include "proof/lffc_run.h"
#include "proof/loop_parameters.h"
#include "proof/mrc_step.h"
#include "sim/procedures.h"
#include "valvesim/bundled_pipeline.h"
#include "valvesim/procedure_command.h"

namespace valvemap {

// Display units on the command line (MPa, mm, degC), SI in the library options.
struct StaticFlowCommandOptions {
  valvesim::CommonOptions common;
  sim::StaticFlowOptions procedure;
  valvesim::ScaledList spool_mm, load_MPa;
  double supply_MPa = 0.0;  // 0: the procedure's default
};
cli::Runner SetupStaticFlowCommand(CLI::App& tool);
int RunStaticFlow(const StaticFlowCommandOptions& options, std::ostream& out);

struct LowFlowCommandOptions {
  valvesim::CommonOptions common;
  sim::LowFlowOptions procedure;
  valvesim::ScaledList spool_mm, supply_MPa;
  std::string direction = "both";  // both | extension | retraction
};
cli::Runner SetupLowFlowCommand(CLI::App& tool);
int RunLowFlow(const LowFlowCommandOptions& options, std::ostream& out);

struct PrimaryStaticCommandOptions {
  valvesim::CommonOptions common;
  sim::PrimaryStaticOptions procedure;
  valvesim::ScaledList supply_MPa;
};
cli::Runner SetupPrimaryStaticCommand(CLI::App& tool);
int RunPrimaryStatic(const PrimaryStaticCommandOptions& options, std::ostream& out);

struct PrimaryStepCommandOptions {
  valvesim::CommonOptions common;
  sim::PrimaryStepOptions procedure;
  double supply_MPa = 0.0;
};
cli::Runner SetupPrimaryStepCommand(CLI::App& tool);
int RunPrimaryStep(const PrimaryStepCommandOptions& options, std::ostream& out);

struct PrimaryRampCommandOptions {
  valvesim::CommonOptions common;
  sim::PrimaryRampOptions procedure;
  double supply_MPa = 0.0;
};
cli::Runner SetupPrimaryRampCommand(CLI::App& tool);
int RunPrimaryRamp(const PrimaryRampCommandOptions& options, std::ostream& out);

struct MainStepCommandOptions {
  valvesim::CommonOptions common;
  sim::MainStepOptions procedure;
  double supply_MPa = 0.0;
};
cli::Runner SetupMainStepCommand(CLI::App& tool);
int RunMainStep(const MainStepCommandOptions& options, std::ostream& out);

struct SinusoidCommandOptions {
  valvesim::CommonOptions common;
  sim::SinusoidOptions procedure;
  valvesim::ScaledList supply_MPa;
  double amplitude_mm = 0.0;
};
cli::Runner SetupSinusoidCommand(CLI::App& tool);
int RunSinusoid(const SinusoidCommandOptions& options, std::ostream& out);

struct RigCommandOptions {
  std::string output_path;  // empty: print on stdout
};
cli::Runner SetupRigCommand(CLI::App& tool);
int RunRig(const RigCommandOptions& options, std::ostream& out);

// Closed loop on the virtual rig (lib/proof): the exported controller's documents in the loop.
struct MrcStepCommandOptions {
  proof::LoopDocuments documents;
  proof::MrcStepOptions procedure;
  valvesim::BundledOptions bundled;  // without documents: fit them from data/ first
  valvesim::ScaledList steps_mm, supply_MPa;
  std::string rig_path;
  std::string plot_directory;
  std::string csv_directory;
  cli::OutputOptions output;
};
cli::Runner SetupMrcStepCommand(CLI::App& tool);
int RunMrcStep(const MrcStepCommandOptions& options, std::ostream& out);

struct LffcCommandOptions {
  proof::LoopDocuments documents;
  proof::LffcOptions loop;
  valvesim::BundledOptions bundled;  // without documents: fit them from data/ first
  std::vector<std::string> case_names;  // empty: the whole matrix
  std::string rig_path;
  std::string plot_directory;
  std::string csv_directory;
  cli::OutputOptions output;
  bool drift = false;                   // --drift: the constant-velocity matrix on a drifting valve
  std::string adapt_bound = "20%";      // --adapt-bound of the online update
  proof::LffcDriftOptions drift_options;
};
cli::Runner SetupLffcCommand(CLI::App& tool);
int RunLffc(const LffcCommandOptions& options, std::ostream& out);

// Recorded runs scored by the closed-loop commands' rules (lib/proof/recorded_run_scores.h).
struct ScoreLffcCommandOptions {
  std::vector<std::string> runs;
  cli::IngestOptions ingest;
  proof::LffcOptions loop;  // the scoring rules' settings (tip length)
  std::string rig_path;     // the range of motion
  cli::OutputOptions output;
};
cli::Runner SetupScoreLffcCommand(CLI::App& tool);
int RunScoreLffc(const ScoreLffcCommandOptions& options, std::ostream& out);

struct ScoreStepCommandOptions {
  std::vector<std::string> runs;
  cli::IngestOptions ingest;
  cli::OutputOptions output;
};
cli::Runner SetupScoreStepCommand(CLI::App& tool);
int RunScoreStep(const ScoreStepCommandOptions& options, std::ostream& out);

}  // namespace valvemap
