// The runtime's linearizing feedforward velocity controller (vm_feedforward_step, thesis Fig. 5.8)
// in the loop on the virtual rig's cylinder circuit (valve + hoses + cylinder + arm + instruments,
// sim/rig_simulator.h Circuit::kCylinder) at the control period, and the thesis's test matrix of
// Sec. 5.5: constant angular velocity (24 cases), sinusoidal velocity (3), varying supply
// pressure with the reference models of eq 2.39 and eq 5.11.
//
// How a case is judged: lffc_score.h (the same function scores recorded runs).
//
// Preview (runtime/feedforward_controller.h): the desired trajectory of every case is known
// ahead, so the runner passes the controller the desired angular velocity at t + preview_s, the
// lag of the reference model the case runs (export/reference_model_lag.h), and at t +
// reversal_lead_s (export/reversal_lead.h), for the spool to cross the overlap ahead of a
// reversal. With preview on, each case also runs without either (the thesis's controller, same
// noise stream), and both sets of figures are reported.
#pragma once

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "base/error.h"
#include "proof/lffc_score.h"
#include "proof/thesis_results.h"
#include "runtime/runtime.h"
#include "sim/flow_gain_drift.h"
#include "sim/rig.h"

namespace valvemap::proof {

class OnlineMapAdaptation;

enum class LffcGroup { kConstantVelocity, kSinusoid, kVaryingSupply };
const char* ToString(LffcGroup group);

// Which spool reference model the case runs (the designed one, as exported, is the eq 2.39
// reduction for this valve; eq 5.11 is the thesis's faster model, design/thesis_controller.h).
enum class ReferenceModel { kDesigned, kEq511 };
const char* ToString(ReferenceModel reference);

struct LffcCase {
  std::string name;  // file-name safe, e.g. "const+0.1_4.14MPa"
  LffcGroup group = LffcGroup::kConstantVelocity;
  double velocity_rad_s = 0.0;  // constant and varying-supply cases: desired theta'
  double amplitude_rad = 0.0;   // sinusoid: theta_d = centre - amplitude cos(2 pi f t)
  double frequency_Hz = 0.0;
  double supply_Pa = 0.0;        // fixed supply, or the mean of the varying one
  double supply_swing_Pa = 0.0;  // varying: triangle wave +-swing about supply_Pa ...
  double supply_period_s = 0.0;  // ... of this period, starting at the top
  ReferenceModel reference = ReferenceModel::kDesigned;
  std::optional<double> thesis_pct;  // the thesis's mean %RSRE for this case, where printed
};

struct LffcOptions {
  double temperature_degC = thesis::kClosedLoopOil_degC;
  double transient_s = 0.5;                           // start transient left out of the figures
  double end_margin_rad = 0.5 * thesis::kDegree_rad;  // constant cases stop this short of the far stop
  double near_null_fraction = 0.2;  // sinusoids: |w_d| below this fraction of the peak is not evaluated
  double in_zone_fraction = 0.9;    // in_zone rule
  double tip_link_length_m = 1.2;   // tip of the arm from the pivot C, for the vertical error: twice
                                    // the rig's 0.6 m centre of mass (a uniform link; the thesis
                                    // prints no length)
  std::uint64_t seed = 1;
  bool preview = true;        // command the flow for t + the reference model's lag; false: the thesis's controller
  bool reversal_lead = true;  // with preview, also send the spool across the overlap the controller's
                              // reversal_lead_s ahead of each reversal; false: preview alone

  Expected<void> Validate() const;
};

// The scoring rules of these options on the rig's range of motion.
LffcScoringRules ScoringRules(const LffcOptions& options, const ArmGeometry& arm);

// One sample per control period.
struct LffcTrace {
  std::vector<double> t_s, desired_rad_s, measured_rad_s, desired_angle_rad, measured_angle_rad;
  std::vector<double> supply_Pa, blank_Pa, dp_Pa, flow_desired_m3_per_s, spool_command_m, spool_m, rsre_pct;
  std::vector<char> in_zone, evaluated;
};

// The figures (LffcScore: with preview when it is on) and the record they were read from.
struct LffcResult : LffcScore {
  LffcCase spec;
  double preview_s = 0.0;                    // the preview the controller ran with [s]
  double reversal_lead_s = 0.0;              // the reversal lead it ran with [s]
  std::optional<LffcScore> without_preview;  // the same case with preview_s = 0 (preview on only)
  LffcTrace trace;
};

// The thesis's matrix (thesis_results.h): 24 constant-velocity cases (velocity-major within each
// supply), the 3 sinusoids at 5.17 MPa (and the same with eq 5.11's reference model, beyond the
// thesis), and 0.1 and 0.2 rad/s under a supply swinging 4.14 .. 6.21 MPa (a 4 s triangle) with
// each reference model.
std::vector<LffcCase> ThesisLffcMatrix();

// A case run as part of a session of cases back to back on a valve whose flow law drifts
// (lffc_drift.h): the drift is read on the session's clock, and the online map update, when
// given, carries over from case to case.
struct LffcSession {
  sim::FlowGainDrift drift;
  double start_s = 0.0;                       // the case's start on the session's clock [s]
  OnlineMapAdaptation* adaptation = nullptr;  // null: the exported maps throughout
};

// Runs one case, noise stream `stream`, with the controller's preview_s (the reference model's lag
// when the case swaps it for eq 5.11) when options.preview holds, else with none; with preview
// also without it (not in a session: the session's valve and maps have moved on). Precondition:
// the controller's structs are usable.
LffcResult RunLffcCase(const sim::Rig& rig, const vm_feedforward_controller& controller, const LffcCase& spec,
                       const LffcOptions& options, std::uint64_t stream, const LffcSession* session = nullptr);

// Runs every case (case i on stream i). kUsage when the options are out of range.
Expected<std::vector<LffcResult>> RunLffcMatrix(const sim::Rig& rig, const vm_feedforward_controller& controller,
                                                const std::vector<LffcCase>& cases, const LffcOptions& options);

}  // namespace valvemap::proof
