// valvemap export model.json [--zone zone.json] [--controller controller.json] [--prefix NAME]
//   [--meter-out model_at.json] [--meter-out-bias M] -o valve_params.h [--golden FILE] [--json]
//   [--adapt [--adapt-bound 20%] [--forgetting L] [--covariance-initial P0] [--covariance-max P] [--common-drift Q]
//    [--steady-window-s S] [--steady-tolerance F]]
// --meter-out writes that model (valvemap fit --edge AT) as the runtime's meter-out map; without
// it a warning on stderr says that meter-out reuses the meter-in map.
// The generated C header for the runtime (lib/export/c_header.h) and, with --golden, the golden
// vectors a target build must reproduce (lib/export/golden_vectors.h). Both written atomically.
// stdout: a summary (--json: document valvemap/export/1 with the parameters in SI,
// `spool_max_m`, `first_order_gain_Pa05_per_m2`, `zone_vertices`, `has_spool_controller`,
// `header`, `golden`, `meter_out_own_map`, `meter_out_spool_max_m`, `meter_out_bias_m`,
// `meter_out_deadzone_m` (the meter-out model's deadzone, null when not estimated), provenance).
#pragma once

#include <iosfwd>
#include <string>

#include "export/export_artifacts.h"

namespace valvemap {

struct ExportCommandOptions {
  ExportOptions export_options;
  std::string header_path;
  std::string golden_path;
  bool json = false;
  bool adapt = false;               // --adapt: the online map update's settings into the header
  std::string adapt_bound = "20%";  // --adapt-bound, a fraction or a percentage
  MapAdaptationOptions adaptation;  // the rest of them (bound set from adapt_bound)
};

int RunExport(const ExportCommandOptions& options, std::ostream& out);

}  // namespace valvemap
