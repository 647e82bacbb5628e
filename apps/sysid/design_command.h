// sysid design plant.json [--pole -18.4] [--ts 0.001] [--integrator]
//   [--reference-plant-gain K] [--loop-gain P] [--spool-gain P] [--json] [-o controller.json]
// The model-reference spool controller (thesis Sec. 2.3) from the corner plants of a
// valvemap/valve-plant/1 document (lib/design/controller_design.h); document
// valvemap/controller/1 (lib/design/controller_document.h).
#pragma once

#include <iosfwd>
#include <optional>
#include <string>

#include "common/cli.h"
#include "design/controller_design.h"

namespace valvemap {

struct DesignCommandOptions {
  std::string plant_path;
  std::string primary_path;  // primary-stage document: its identified saturation is the output limit
  ControllerDesignOptions design;
  cli::OutputOptions output;
};

int RunDesign(const DesignCommandOptions& options, std::ostream& out);

}  // namespace valvemap
