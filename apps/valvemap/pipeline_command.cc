// valvemap pipeline DESCRIPTION [--data DIR] [--work DIR] [--tools DIR] [--quiet]
// Runs a pipeline description (lib/pipeline/pipeline_run.h; the bundled one is
// data/pipeline.toml, which scripts/demo runs): every step's command line, then what it printed.
// Exit 0 when every step ran, 2 usage, 3 a malformed description or a failed step (which one,
// its exit status and the tail of its stderr on stderr; its documents are not written).
#include <iostream>
#include <memory>

#include "pipeline/pipeline_run.h"
#include "valvemap/commands.h"

namespace valvemap {
namespace {

constexpr const char* kPipelineTool = "valvemap pipeline";

}  // namespace

cli::Runner SetupPipelineCommand(CLI::App& tool) {
  auto options = std::make_shared<pipeline::PipelineRunOptions>();
  auto quiet = std::make_shared<bool>(false);
  CLI::App* command =
      tool.add_subcommand("pipeline",
                          "Run a pipeline description (e.g. data/pipeline.toml): recordings to models, zone, "
                          "controller and header in one work directory");
  command->add_option("DESCRIPTION", options->description_path, "Pipeline description (TOML)")
      ->required()
      ->check(CLI::ExistingFile);
  command->add_option("--data", options->data_dir, "{data} directory (default: the description's directory)");
  command->add_option("--work", options->work_dir, "{work}: where the documents are written (created)")
      ->capture_default_str();
  command->add_option("--tools", options->tools_dir,
                      "Directory of valvemap, sysid, valvesim (default: this executable's)");
  command->add_flag("--quiet", *quiet, "Print only the command lines, not what each step printed");
  options->work_dir = "out/pipeline";
  return [options, quiet] {
    options->show_output = !*quiet;
    Expected<regress::Pipeline> run = pipeline::RunPipeline(*options, std::cout);
    if (!run) return cli::ReportError(kPipelineTool, run.error());
    std::cout << "pipeline: " << run->steps.size() << " steps done; documents in " << options->work_dir << "\n";
    return static_cast<int>(ExitCode::kOk);
  };
}

}  // namespace valvemap
