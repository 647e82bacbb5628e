// What the closed loop runs: the runtime's parameter structs, built exactly as `valvemap export`
// builds the header (export/runtime_parameters.h MakeRuntimeParameters) from the valve map, zone
// and controller documents, plus the arm. The controller's arm is the header's (or the arm
// document's, valvemap export --arm) when it has one, so the controller side needs no rig file;
// otherwise it comes from the rig description the simulator runs (rig.h ArmParameters and
// CylinderParameters), the piston area its cap-side area. The plant is always the rig.
#pragma once

#include <string>
#include <vector>

#include "base/error.h"
#include "export/runtime_parameters.h"
#include "runtime/runtime.h"
#include "sim/rig.h"
#include "stage/transfer_function.h"

namespace valvemap::proof {

struct LoopDocuments {
  std::string model_path;            // valvemap/orifice-model/1 (required)
  std::string zone_path;             // valvemap/zone/1 (optional; without it every point is out of zone)
  std::string controller_path;       // valvemap/controller/1 (required)
  double meter_out_bias_m = 0.0;     // the export's --meter-out-bias
  std::string header_path;           // instead of the three: a header `valvemap export` wrote
  std::string meter_out_model_path;  // the export's --meter-out (optional: the meter-out edge's own map)
  std::string meter_out_zone_path;   // the export's --meter-out-zone (optional: that map's zone)
  std::string arm_path;              // the export's --arm (optional: without it the rig's arm)
};

// The loop's parameters and where they came from.
struct LoopInputs {
  RuntimeParameters parameters;          // with a spool controller
  std::vector<std::string> input_files;  // the documents read, for the provenance
  std::string banner;                    // one line per document for the table's head
};

// The runtime structs of the documents, read as `valvemap export` reads them
// (export/export_artifacts.h ReadExportDocuments), or the header read back (header_reader.h) when
// header_path is set. kBadInput naming the file (file:line:column for a syntax error) when one is
// unreadable or malformed, or the header has no spool controller; kUsage without a model or
// controller path, or with both a header and documents.
Expected<LoopInputs> ReadLoopParameters(const LoopDocuments& documents);

// The runtime's arm (eqs 4.2, 4.11, 4.21) for the rig's geometry: l_BC = |r_BC| (eq 4.1),
// l_AC = l_CA, offset atan(l_BD / l_DC) (eq 4.2), the rig's range, cap-side piston area.
vm_arm ArmFromRig(const sim::Rig& rig);

// The LFFC of Fig. 5.8 (vm_feedforward_controller), its arm parameters.arm or else
// ArmFromRig(rig). Precondition: parameters carry a spool controller. Without a zone the zone is empty (everything out
// of zone, flagged).
vm_feedforward_controller MakeFeedforwardController(const RuntimeParameters& parameters, const sim::Rig& rig);

// `controller` with its reference model replaced by `reference` (a second-order, strictly
// proper model such as eq 5.11), discretised exactly (ZOH) at the controller's period into the
// same controllable canonical form `sysid design` exports. Precondition: reference of order 2
// with a constant numerator.
vm_spool_controller WithReferenceModel(const vm_spool_controller& controller, const TransferFunction& reference);

}  // namespace valvemap::proof
