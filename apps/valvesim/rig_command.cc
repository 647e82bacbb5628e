#include <iostream>
#include <memory>

#include "base/atomic_file.h"
#include "base/json_document.h"
#include "valvesim/commands.h"

namespace valvemap {

cli::Runner SetupRigCommand(CLI::App& tool) {
  auto options = std::make_shared<RigCommandOptions>();
  CLI::App* command = tool.add_subcommand(
      "rig", "Print the default (thesis) rig description, valvemap/rig/1 JSON: a template for --rig");
  command->add_option("-o,--output", options->output_path, "Write it to this file (atomically) instead of stdout");
  return [options] { return RunRig(*options, std::cout); };
}

int RunRig(const RigCommandOptions& options, std::ostream& out) {
  const Expected<std::string> text = SerializeDocument(sim::RigToJson(sim::DefaultRig()));
  if (!text) return cli::ReportError("valvesim rig", text.error());
  if (options.output_path.empty()) {
    out << *text;
    return static_cast<int>(ExitCode::kOk);
  }
  if (Expected<void> written = WriteFileAtomically(options.output_path, *text); !written) {
    return cli::ReportError("valvesim rig", written.error());
  }
  return static_cast<int>(ExitCode::kOk);
}

}  // namespace valvemap
