#include "valvemap/flow_source_options.h"

#include <algorithm>

namespace valvemap::cli {

Expected<ReadOptions> FlowSourceOptions::ToReadOptions(const IngestOptions& ingest, std::vector<Role> required) const {
  if (from_displacement()) {
    std::erase(required, Role::kFlow);
    for (const Role role : {Role::kCylinder, Role::kTime}) {
      if (std::find(required.begin(), required.end(), role) == required.end()) {
        required.push_back(role);
      }
    }
  }
  Expected<ReadOptions> read = ingest.ToReadOptions(required);
  if (!read || !from_displacement() || RoleFromString(displacement_column) == Role::kCylinder) {
    return read;
  }
  const auto given = read->column_overrides.find(Role::kCylinder);
  if (given != read->column_overrides.end() && given->second != displacement_column) {
    return UsageError("--flow-from-displacement " + displacement_column + ": --column cyl=" + given->second +
                      " names another column");
  }
  read->column_overrides[Role::kCylinder] = displacement_column;
  return read;
}

Expected<std::vector<DisplacementFlow>> FlowSourceOptions::Apply(const std::string& tool,
                                                                 std::vector<Recording>* recordings,
                                                                 std::optional<MeteringEdge> edge,
                                                                 std::ostream& warnings) const {
  if (!from_displacement()) return std::vector<DisplacementFlow>{};
  DisplacementFlowOptions options;
  options.areas.piston_area_m2 = piston_area_m2;
  options.areas.rod_area_m2 = rod_area_m2;
  options.velocity_window_s = velocity_window_s;
  if (edge) options.port_side = WorkPortSide(*edge);
  std::vector<std::string> found;
  Expected<std::vector<DisplacementFlow>> flows = UseDisplacementFlow(recordings, options, &found);
  for (const std::string& warning : found) warnings << tool << ": warning: " << warning << "\n";
  return flows;
}

nlohmann::json FlowSourceOptions::ToJson() const {
  // An option not given is left out (a document holds no null: that is how a NaN would read).
  nlohmann::json options = {{"flow_from_displacement", displacement_column}};
  if (piston_area_m2) options["piston_area_m2"] = *piston_area_m2;
  if (rod_area_m2) options["rod_area_m2"] = *rod_area_m2;
  if (velocity_window_s) options["velocity_window_s"] = *velocity_window_s;
  return options;
}

void AddFlowSourceOptions(CLI::App& command, FlowSourceOptions& options) {
  command.add_option("--flow-from-displacement", options.displacement_column,
                     "Flow = piston area x velocity of this cylinder position column (header, "
                     "any length unit, or the role cyl) instead of the flow meter (thesis "
                     "Sec. 3.2.3)");
  command.add_option("--piston-area-m2", options.piston_area_m2,
                     "Blank-side piston area [m^2] (else metadata piston_area_m2 or 'piston "
                     "area: A UNIT')");
  command.add_option("--rod-area-m2", options.rod_area_m2,
                     "Rod-side area [m^2] (else metadata rod_area_m2 or 'rod area'): for the B-port "
                     "edges (--edge PB, BT), and without --edge while retracting; the A-port edges "
                     "(PA, AT) use the blank side's");
  command.add_option("--velocity-window-s", options.velocity_window_s,
                     "Velocity window [s] (else chosen from the sample rate and the LVDT noise)");
}

}  // namespace valvemap::cli
