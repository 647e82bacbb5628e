// The no-argument mode of `valvesim lffc` and `valvesim mrc-step`: the bundled pipeline
// (data/pipeline.toml, lib/pipeline) run on the bundled recordings into a work directory, whose
// documents (model.json and zone.json of the meter-in edge, model_meter_out.json and
// zone_meter_out.json of the meter-out edge, controller.json or, with --no-integrator,
// controller_type0.json) the loop then reads: the documents scripts/demo writes.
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

// The bundled pipeline description: <checkout>/data/pipeline.toml.
std::string BundledPipelineDescription();

// Runs the bundled pipeline on `data_directory` into `work_directory`, one line per step on
// `progress` (the step's command line); the loop's documents. kBadInput naming the step when one
// fails (its exit status and the tail of its stderr).
Expected<proof::LoopDocuments> RunBundledPipeline(const std::string& data_directory, const std::string& work_directory,
                                                  bool integrator, std::ostream& progress);

// What the closed-loop commands add for the no-argument mode.
struct BundledOptions {
  std::string data_directory = BundledDataDirectory();
  std::string work_directory = BundledWorkDirectory();
  // The controller designed with an integrator (thesis future work 1; controller.json, the one
  // the pipeline exports) or the thesis's type-0 design (controller_type0.json).
  bool integrator = true;
};
// Registers what both closed-loop commands take: --model, --zone, --controller, --meter-out-bias
// (the documents) or --header, --rig, --seed, --temperature-degC, and the no-argument mode's --data, --work,
// --[no-]integrator.
void AddLoopOptions(CLI::App& command, proof::LoopDocuments& documents, std::string& rig_path, std::uint64_t& seed,
                    double& temperature_degC, BundledOptions& bundled);

// The loop's parameters: from the documents or header when any is given (proof::ReadLoopParameters), else
// from RunBundledPipeline (progress on `progress`).
Expected<proof::LoopInputs> LoadLoop(const proof::LoopDocuments& documents, const BundledOptions& bundled,
                                     std::ostream& progress);

}  // namespace valvemap::valvesim
