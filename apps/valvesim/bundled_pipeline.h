// The no-argument mode of `valvesim lffc` and `valvesim mrc-step`: scripts/demo's pipeline run
// in-process on the bundled recordings (data/), by calling the same Run... functions the
// valvemap and sysid subcommands run (so the documents are those the commands would write), in
// the same order and with the same options:
//   valvemap fit sim-static/*.csv sim-lowflow/*.csv            -> model.json
//   valvemap zone model.json sim-static/*.csv sim-sinusoid/*.csv --grid 8x8 -> zone.json
//   sysid static sim-primary/primary-static_*.csv              -> primary_static.json
//   sysid step sim-primary/primary-step_*.csv --gain-law ...   -> primary.json
//   sysid step sim-main/*.csv --stage main --primary ... --fix m=0.2174 --fix k=3720 -> main.json
//   sysid step --stage valve --primary ... --main ... --supply-range-pa 3.45e6,6.89e6 -> plant.json
//   sysid design plant.json --integrator (unless --no-integrator) -> controller.json
// The documents are written into `work_directory` (kept: they are the run's inputs).
#pragma once

#include <CLI/CLI.hpp>
#include <cstdint>
#include <iosfwd>
#include <string>

#include "base/error.h"
#include "proof/loop_parameters.h"

namespace valvemap::valvesim {

// Where the bundled recordings are: <checkout>/data.
std::string BundledDataDirectory();
// Where the no-argument mode writes its documents: <checkout>/out/loop.
std::string BundledWorkDirectory();

// Runs the pipeline; one progress line per step on `progress`. kBadInput naming the step when
// a step fails (the step's own message is on stderr), or when data_directory lacks a folder.
Expected<proof::LoopDocuments> RunBundledPipeline(const std::string& data_directory,
                                                  const std::string& work_directory, bool integrator,
                                                  std::ostream& progress);

// What the closed-loop commands add for the no-argument mode.
struct BundledOptions {
  std::string data_directory = BundledDataDirectory();
  std::string work_directory = BundledWorkDirectory();
  // sysid design --integrator (thesis future work 1): on by default here, unlike scripts/demo,
  // because it improves the matrix (README, "Closed loop on the virtual rig").
  bool integrator = true;
};
// Registers what both closed-loop commands take: --model, --zone, --controller, --meter-out-bias
// (the documents) or --header, --rig, --seed, --temperature-degC, and the no-argument mode's --data, --work,
// --[no-]integrator.
void AddLoopOptions(CLI::App& command, proof::LoopDocuments& documents, std::string& rig_path,
                    std::uint64_t& seed, double& temperature_degC, BundledOptions& bundled);

// The loop's parameters: from the documents or header when any is given (proof::ReadLoopParameters), else
// from RunBundledPipeline (progress on `progress`).
Expected<proof::LoopInputs> LoadLoop(const proof::LoopDocuments& documents, const BundledOptions& bundled,
                                     std::ostream& progress);

}  // namespace valvemap::valvesim
