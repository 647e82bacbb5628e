// The flow-source flags of valvemap fit, zone and predict, spelled and applied the same way in
// each (the flow from displacement: lib/orifice/displacement_flow.h):
//   --flow-from-displacement COLUMN   the cylinder position column (its header, any length
//                                     unit, or the role name cyl); the flow meter is not used
//   --piston-area-m2 A, --rod-area-m2 A   areas [m^2] (else the recording's metadata)
//   --velocity-window-s W                 a fixed velocity window [s] (else chosen from the data)
#pragma once

#include <CLI/CLI.hpp>
#include <nlohmann/json.hpp>
#include <optional>
#include <ostream>
#include <string>
#include <vector>

#include "base/error.h"
#include "common/ingest_options.h"
#include "log/recording.h"
#include "orifice/displacement_flow.h"
#include "orifice/metering_edge.h"

namespace valvemap::cli {

struct FlowSourceOptions {
  std::string displacement_column;  // empty: the flow meter (role q)
  std::optional<double> piston_area_m2;
  std::optional<double> rod_area_m2;
  std::optional<double> velocity_window_s;

  bool from_displacement() const { return !displacement_column.empty(); }
  // The ingestion for these flags: with a displacement column, `required` loses q and gains cyl
  // and t, and a header other than "cyl" becomes --column cyl=HEADER (a usage error when
  // --column cyl= names another column).
  Expected<ReadOptions> ToReadOptions(const IngestOptions& ingest, std::vector<Role> required) const;
  // Replaces the recordings' flow by the flow from displacement (nothing for the meter), with
  // the area of `edge`'s work port (orifice/metering_edge.h WorkPortSide) or, without an edge,
  // of the filling side; warnings to `warnings` as "tool: warning: ...".
  Expected<std::vector<DisplacementFlow>> Apply(const std::string& tool, std::vector<Recording>* recordings,
                                                std::optional<MeteringEdge> edge, std::ostream& warnings) const;
  // The flags as recorded in provenance.
  nlohmann::json ToJson() const;
};

void AddFlowSourceOptions(CLI::App& command, FlowSourceOptions& options);

}  // namespace valvemap::cli
