// The runtime's parameter structs (lib/runtime, double build) filled from the toolkit's models:
// the valve map (orifice-model/1), the zone (zone/1) and the controller (controller/1). This is
// what `valvemap export` prints into the generated header.
#pragma once

#include <array>
#include <nlohmann/json.hpp>
#include <optional>
#include <string>
#include <vector>

#include "base/error.h"
#include "design/controller_document.h"
#include "kinematics/arm_document.h"
#include "orifice/modified_orifice.h"
#include "runtime/runtime.h"

namespace valvemap {

// The parts of a valvemap/zone/1 document the runtime checks against (axes dp_Pa, q_m3_per_s).
struct ExportZone {
  bool empty = true;
  std::vector<std::vector<std::array<double, 2>>> polygons;  // [dp_Pa, q_m3_per_s] vertices
  std::optional<std::array<double, 4>> rectangle;            // dp_min, q_min, dp_max, q_max
};

// Reads the zone document. kBadInput "path: field: expected ..." when a field is malformed, the
// axes are not ["dp_Pa", "q_m3_per_s"], or the polygons exceed the runtime's VM_ZONE_MAX_*.
Expected<ExportZone> ReadExportZone(const std::string& path);

// The same from a parsed zone document (schema already checked: ParseDocument); `path` names it
// in messages.
Expected<ExportZone> ExportZoneFromDocument(const nlohmann::ordered_json& document, const std::string& path);

struct RuntimeParameters {
  vm_valve_map map{};
  vm_metering metering{};
  vm_first_order_inverse_params first_order{};
  std::optional<vm_zone> zone;            // of the meter-in map
  std::optional<vm_zone> zone_meter_out;  // of the meter-out map (SetMeterOutZone); absent: `zone`
                                          // serves both edges
  std::optional<vm_spool_controller> spool_controller;
  // The machine's arm (geometry eqs 4.2, 4.11, 4.21, range of motion, blank-side piston area),
  // from a valvemap/arm/1 document (ArmFromDocument); absent: the header carries no arm.
  std::optional<vm_arm> arm;
  double preview_s = 0.0;        // the feedforward's preview: the reference model's lag (0 without a controller)
  double reversal_lead_s = 0.0;  // the feedforward's reversal lead (reversal_lead.h; 0 without the
                                 // controller's slew rate)
  // The online map update (valvemap export --adapt, export/map_adaptation.h): its RLS settings
  // and the steadiness gate of the points it takes.
  std::optional<vm_map_update_config> map_update;
  std::optional<vm_steady_flow_gate> steady_flow;
  bool monotone_branch_cut = false;  // [spool_min_m, spool_max_m] narrower than [0, x_max] (Q falls outside)
};

// The monotone branch of eq 3.8 the inverse uses: the interval [lo, hi] of [0, x_max_m] on which
// Q rises with x for every dP of the domain and which covers most of the data's openings
// [x_min_m, x_max_m] (a fitted map can fall near x = 0, where it had no data). dQ/dx =
// sqrt(dP) [(m + x m') dP + (b + x b')] is linear in dP, so checking dP_min and dP_max covers
// the domain. {0, x_max_m} when Q rises throughout; {0, 0} when it rises nowhere.
std::array<double, 2> MonotoneSpoolRange(const ModifiedOrifice& model);

// The fourteen numbers of a runtime valve map in the header's order: C1..C6 (eq 3.8), the
// inverse's opening range [m] and the data domain (x [m], dP [Pa], Q [m^3/s]). Two maps with
// the same values are the same map.
std::array<double, 14> ValveMapValues(const vm_valve_map& map);

// The runtime structs. The map's opening range is MonotoneSpoolRange; both metering edges
// use the one model (measured on the positive side, Sec. 5.3: SetMeterOutMap gives the
// meter-out edge its own) with the meter-out deadzone bias;
// the first-order solver's gain is deadbeat at the largest K of the domain (stable everywhere:
// K_s dT K <= 1); the controller's reference model, gains and limits as designed, commands
// limited to the map's opening range, the preview its lag (reference_model_lag.h). kBadInput when the model's domain is
// unusable (x_max <= 0, dp_max <= 0) or the bias is negative.
Expected<RuntimeParameters> MakeRuntimeParameters(const ModifiedOrifice& model, const std::optional<ExportZone>& zone,
                                                  const std::optional<ControllerParameters>& controller,
                                                  double meter_out_bias_m);

// The meter-out edge's own map (an A->T fit, valvemap fit --edge AT: on |x| of the negative
// spool, its flow positive) into parameters->metering.meter_out, with its own monotone opening
// range and data domain; the meter-in map, the first-order gain and the controller's command
// limit stay the meter-in map's. kBadInput as MakeRuntimeParameters for an unusable map.
Expected<void> SetMeterOutMap(const ModifiedOrifice& meter_out, RuntimeParameters* parameters);

// The runtime's arm from an identified arm (kinematics/arm_document.h): l_BC, l_AC, the angle
// offset theta - theta* (eq 4.2), the range of motion and the blank-side piston area.
vm_arm RuntimeArm(const ArmDocument& arm);

// The runtime's zone (polygons and rectangle in SI, as vm_in_zone checks them).
vm_zone RuntimeZone(const ExportZone& zone);

// Gives the meter-out edge the zone of its own map (valvemap zone on the meter-out map and the
// retraction runs), checked when the actuator retracts.
void SetMeterOutZone(const ExportZone& zone, RuntimeParameters* parameters);

}  // namespace valvemap
