#include "pipeline/pipeline_run.h"

#include <filesystem>
#include <fstream>
#include <ostream>

#include "base/tools_directory.h"
#include "regress/case_run.h"

namespace valvemap::pipeline {
namespace {

namespace fs = std::filesystem;

std::string CommandLine(const regress::Step& step) {
  std::string line = "$";
  for (const std::string& word : step.args) line += " " + word;
  if (!step.stdout_file.empty()) line += " > " + step.stdout_file;
  return line;
}

}  // namespace

Expected<void> PipelineRunOptions::Validate() const {
  if (description_path.empty()) return UsageError("pipeline: expected a description file");
  if (work_dir.empty()) return UsageError("pipeline: expected a work directory");
  std::error_code error;
  if (!tools_dir.empty() && !fs::is_directory(tools_dir, error)) {
    return UsageError("--tools: expected the directory of valvemap, sysid and valvesim, got \"" + tools_dir + "\"");
  }
  return {};
}

Expected<regress::Pipeline> RunPipeline(const PipelineRunOptions& options, std::ostream& out) {
  if (Expected<void> valid = options.Validate(); !valid) return std::unexpected(valid.error());
  Expected<regress::Pipeline> pipeline = regress::ReadPipeline(options.description_path);
  if (!pipeline) return std::unexpected(pipeline.error());
  std::error_code error;
  const fs::path work = fs::absolute(options.work_dir).lexically_normal();
  fs::create_directories(work, error);
  if (error) return BadInput(work.string() + ": cannot create the work directory: " + error.message());
  regress::CaseEnvironment environment;
  environment.tools_dir = options.tools_dir.empty() ? ToolsDirectory() : options.tools_dir;
  environment.data_dir = options.data_dir.empty()
                             ? fs::absolute(options.description_path).parent_path().lexically_normal().string()
                             : fs::absolute(options.data_dir).lexically_normal().string();
  environment.work_dir = work.string();
  for (std::size_t i = 0; i < pipeline->steps.size(); ++i) {
    const regress::Step& step = pipeline->steps[i];
    out << CommandLine(step) << "\n" << std::flush;
    if (auto ran = regress::RunStep(step, i, environment, pipeline->step_timeout_s); !ran) {
      return BadInput(options.description_path + ": " + ran.error());
    }
    if (options.show_output && step.stdout_file.empty()) {
      std::ifstream printed(work / regress::StepStdoutFile(step, i), std::ios::binary);
      out << printed.rdbuf() << "\n" << std::flush;
    }
  }
  return pipeline;
}

}  // namespace valvemap::pipeline
