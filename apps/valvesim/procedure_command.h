// What every valvesim procedure subcommand shares: --seed, -o DIR, --rig FILE, and running the
// procedure's library function then writing one CSV per run (lib/sim/procedures.h).
#pragma once

#include <CLI/CLI.hpp>
#include <cstdint>
#include <functional>
#include <iosfwd>
#include <string>
#include <vector>

#include "base/error.h"
#include "sim/procedures.h"

namespace valvemap::valvesim {

struct CommonOptions {
  std::uint64_t seed = 1;
  std::string output_directory;  // required
  std::string rig_path;          // empty: the default (thesis) rig
};

// Registers --seed, -o/--output (required) and --rig on `command`.
void AddCommonOptions(CLI::App& command, CommonOptions& options);

// A "--NAME v1,v2,..." list in a display unit (MPa, mm), `scale` SI units per display unit.
struct ScaledList {
  std::vector<double> display;
  double scale = 1.0;
  // Replaces `si` with the given values (in SI) when the option was given.
  void ApplyTo(std::vector<double>& si) const;
};
void AddScaledList(CLI::App& command, const std::string& name, ScaledList& list, double scale,
                   const std::string& description);

// The valve tests' command triangle and conditions (flow-triangle, pressure-gain,
// internal-leakage): --peak-V, --step-V, --hold-s, --valve-drop-MPa, --temperature-degC,
// --rate-Hz. `valve_drop_MPa` is applied by ApplyValveDrop (0: the default).
struct ValveTestCommandOptions {
  CommonOptions common;
  sim::CommandTriangle triangle;
  sim::ValveTestConditions conditions;
  double valve_drop_MPa = 0.0;
  void ApplyValveDrop() {
    if (valve_drop_MPa != 0.0) conditions.valve_drop_Pa = valve_drop_MPa * 1e6;
  }
};
void AddValveTestOptions(CLI::App& command, ValveTestCommandOptions& options);

// Reads the rig, runs `simulate`, writes the runs to the output directory and prints one line
// per file on `out` (path, rows, duration with units). Returns the exit code (2 for bad
// options, 3 for a bad rig file or an unwritable directory).
int RunProcedure(const std::string& procedure, const CommonOptions& options,
                 const std::function<Expected<std::vector<sim::SimulatedRun>>(const sim::SimulationSetup&)>& simulate,
                 std::ostream& out);

}  // namespace valvemap::valvesim
