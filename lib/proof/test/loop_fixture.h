// Test fixture for the closed-loop proof: a rig whose flow law IS a valve map of eq 3.8 (so the
// feedforward's inverse map is exact), that map, a zone covering it, the MRC designed on the
// thesis's corner plants (eqs 2.37-2.38), and the three documents written to a folder so that
// the documents path of the commands is what the tests run.
#pragma once

#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

#include "base/json_document.h"
#include "design/controller_design.h"
#include "design/controller_document.h"
#include "orifice/orifice_model_file.h"
#include "proof/loop_parameters.h"
#include "sim/rig.h"
#include "stage/thesis_parameters.h"

namespace valvemap::proof::testing {

// A scratch folder removed at the end of the test.
class ScratchDir {
 public:
  explicit ScratchDir(const std::string& stem)
      : path_(std::filesystem::temp_directory_path() / (stem + "_" + std::to_string(::getpid()))) {
    std::filesystem::create_directories(path_);
  }
  ~ScratchDir() { std::filesystem::remove_all(path_); }
  ScratchDir(const ScratchDir&) = delete;
  ScratchDir& operator=(const ScratchDir&) = delete;
  std::string Path(const std::string& name) const { return (path_ / name).string(); }
  std::string Write(const std::string& name, const std::string& text) const {
    std::ofstream(Path(name), std::ios::binary) << text;
    return Path(name);
  }

 private:
  std::filesystem::path path_;
};

// The default rig with one change: every metering edge is a sharp, critically lapped turbulent
// orifice, Q = Cd w x sqrt(2 dP / rho) (eq 3.2 with A = w x, eq 3.1): no overlap, no notches
// (the full edge never opens inside the travel), Cd at its turbulent limit at any flow (a
// critical flow number far below every operating point's), a 1 um clearance (leakage 125x below
// the default rig's, under 0.1 % of the test's flows).
inline sim::Rig ExactMapRig() {
  sim::Rig rig = sim::DefaultRig();
  rig.metering_edge.overlap_m = 0.0;
  rig.metering_edge.notch_end_m = 1.0;  // beyond the 4 mm travel
  rig.metering_edge.notch_area_gradient_m = 5e-3;
  rig.metering_edge.critical_flow_number = 1e-3;
  rig.metering_edge.radial_clearance_m = 1e-6;
  return rig;
}

// The rig's flow law as eq 3.8: C4 = Cd w sqrt(2 / rho), every other coefficient 0.
inline ModifiedOrifice ExactMap(const sim::Rig& rig) {
  ModifiedOrifice model;
  model.c = {0.0,
             0.0,
             0.0,
             rig.metering_edge.discharge_coefficient * rig.metering_edge.notch_area_gradient_m *
                 std::sqrt(2.0 / rig.fluid.density_kg_per_m3),
             0.0,
             0.0};
  model.domain = {0.0, 4e-3, 0.1e6, 8e6, 0.0, 1e-3};
  return model;
}

// The MRC designed on the thesis's corner plants (sysid design's defaults, or with --integrator).
inline ControllerDesign ThesisCornerDesign(bool integrator = false) {
  const std::vector<double> denominator(std::begin(thesis::kCornerDenominator), std::end(thesis::kCornerDenominator));
  const std::vector<DesignCorner> corners = {
      {"high", TransferFunction{{thesis::kHighCornerGain_m_per_V_s3}, denominator}},
      {"low", TransferFunction{{thesis::kLowCornerGain_m_per_V_s3}, denominator}}};
  ControllerDesignOptions options;
  options.integrator = integrator;
  Expected<ControllerDesign> design = DesignController(corners, options);
  VALVEMAP_CHECK(design.has_value() && design->summary.IsSolutionUsable());
  return *design;
}

// Writes model.json, zone.json (a rectangle covering the map's domain) and controller.json.
inline LoopDocuments WriteLoopDocuments(const ScratchDir& dir, const ModifiedOrifice& model,
                                        const ControllerDesign& design) {
  nlohmann::ordered_json controller;
  controller["schema"] = SchemaName(kControllerKind, kControllerVersion);
  controller.update(ControllerBody(design));
  const nlohmann::ordered_json zone = {
      {"schema", SchemaName("zone", 1)},
      {"axes", {"dp_Pa", "q_m3_per_s"}},
      {"empty", false},
      {"rectangle", {{"min", {model.domain.dp_min_Pa, 0.0}}, {"max", {model.domain.dp_max_Pa, 1e-3}}}}};
  LoopDocuments documents;
  documents.model_path = dir.Write("model.json", *SerializeDocument(OrificeModelDocument(model)));
  documents.zone_path = dir.Write("zone.json", *SerializeDocument(zone));
  documents.controller_path = dir.Write("controller.json", *SerializeDocument(controller));
  return documents;
}

}  // namespace valvemap::proof::testing
