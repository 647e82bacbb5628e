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
#include "sim/fleet_lot.h"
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

// The procedures run at one supply pressure.
template <class Procedure>
struct OneSupplyCommandOptions {
  valvesim::CommonOptions common;
  Procedure procedure;
  double supply_MPa = 0.0;  // 0: the procedure's default
};

using PrimaryStepCommandOptions = OneSupplyCommandOptions<sim::PrimaryStepOptions>;
cli::Runner SetupPrimaryStepCommand(CLI::App& tool);
int RunPrimaryStep(const PrimaryStepCommandOptions& options, std::ostream& out);

using PrimaryRampCommandOptions = OneSupplyCommandOptions<sim::PrimaryRampOptions>;
cli::Runner SetupPrimaryRampCommand(CLI::App& tool);
int RunPrimaryRamp(const PrimaryRampCommandOptions& options, std::ostream& out);

using MainStepCommandOptions = OneSupplyCommandOptions<sim::MainStepOptions>;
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

// The valve tests of the datasheet (ISO 10770-1; valvemap datasheet reads them).
struct FlowTriangleCommandOptions : valvesim::ValveTestCommandOptions {};
cli::Runner SetupFlowTriangleCommand(CLI::App& tool);
int RunFlowTriangle(FlowTriangleCommandOptions options, std::ostream& out);

struct PressureGainCommandOptions : valvesim::ValveTestCommandOptions {
  PressureGainCommandOptions() { triangle = sim::PressureGainOptions{}.triangle; }
};
cli::Runner SetupPressureGainCommand(CLI::App& tool);
int RunPressureGain(PressureGainCommandOptions options, std::ostream& out);

struct InternalLeakageCommandOptions : valvesim::ValveTestCommandOptions {
  double meter_full_scale_lpm = sim::InternalLeakageOptions{}.meter_full_scale_m3_per_s * 60000.0;
};
cli::Runner SetupInternalLeakageCommand(CLI::App& tool);
int RunInternalLeakage(InternalLeakageCommandOptions options, std::ostream& out);
// A production lot (lib/sim/fleet_lot.h): the lot's size and defects; the procedures are the
// lot's short end-of-line ones.
struct FleetCommandOptions {
  valvesim::CommonOptions common;
  sim::FleetOptions lot;
};
cli::Runner SetupFleetCommand(CLI::App& tool);
int RunFleet(const FleetCommandOptions& options, std::ostream& out);
struct FreqResponseCommandOptions {
  valvesim::CommonOptions common;
  sim::FreqResponseOptions procedure;
  double rated_mm = 0.0;  // 0: the procedure's default
  double supply_MPa = 0.0;
  double load_MPa = 0.0;
};
cli::Runner SetupFreqResponseCommand(CLI::App& tool);
int RunFreqResponse(const FreqResponseCommandOptions& options, std::ostream& out);
struct KinematicsCommandOptions {
  valvesim::CommonOptions common;
  sim::KinematicsOptions procedure;
  valvesim::ScaledList supply_MPa;
  double min_spool_mm = 0.0, max_spool_mm = 0.0;       // 0: the procedure's default
  double rvdt_noise_deg = -1.0, lvdt_noise_um = -1.0;  // negative: the procedure's default
};
cli::Runner SetupKinematicsCommand(CLI::App& tool);
int RunKinematics(const KinematicsCommandOptions& options, std::ostream& out);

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
  valvesim::BundledOptions bundled;     // without documents: fit them from data/ first
  std::vector<std::string> case_names;  // empty: the whole matrix
  std::string rig_path;
  std::string plot_directory;
  std::string csv_directory;
  cli::OutputOptions output;
  bool drift = false;               // --drift: the constant-velocity matrix on a drifting valve
  std::string adapt_bound = "20%";  // --adapt-bound of the online update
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
