// The runtime's linearizing feedforward velocity controller (vm_feedforward_step, thesis Fig. 5.8)
// in the loop on the virtual rig's cylinder circuit (valve + hoses + cylinder + arm + instruments,
// sim/rig_simulator.h Circuit::kCylinder) at the control period, and the thesis's test matrix of
// Sec. 5.5: constant angular velocity (24 cases), sinusoidal velocity (3), varying supply
// pressure with the reference models of eq 2.39 and eq 5.11.
//
// How a case is judged (the thesis states no filter or window; these are this toolkit's):
//  - measured angular velocity: centred least-squares slope of the RVDT readings over 0.2 s
//    (angular_velocity.h), read every control period;
//  - %RSRE per period: 100 |w_measured - w_desired| / |w_desired| (eq 3.15 with the desired
//    velocity as the reference: a stalled arm reads 100 %, not infinity);
//  - evaluated periods: after the start transient (the first 0.5 s of motion), while the
//    desired motion lasts (constant cases stop 0.5 deg before the far end stop) and the arm is
//    more than 0.5 deg from either end stop, and for the sinusoids only where |w_desired| >= 20 %
//    of its peak (the thesis zeroed the near-null values);
//  - a case is in the zone when the runtime reports in_zone for >= 90 % of its evaluated periods.
#pragma once

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "base/error.h"
#include "proof/thesis_results.h"
#include "runtime/runtime.h"
#include "sim/rig.h"

namespace valvemap::proof {

enum class LffcGroup { kConstantVelocity, kSinusoid, kVaryingSupply };
const char* ToString(LffcGroup group);

// Which spool reference model the case runs (the designed one, as exported, is the eq 2.39
// reduction for this valve; eq 5.11 is the thesis's faster model, design/thesis_controller.h).
enum class ReferenceModel { kDesigned, kEq511 };
const char* ToString(ReferenceModel reference);

struct LffcCase {
  std::string name;  // file-name safe, e.g. "const+0.1_4.14MPa"
  LffcGroup group = LffcGroup::kConstantVelocity;
  double velocity_rad_s = 0.0;   // constant and varying-supply cases: desired theta'
  double amplitude_rad = 0.0;    // sinusoid: theta_d = centre - amplitude cos(2 pi f t)
  double frequency_Hz = 0.0;
  double supply_Pa = 0.0;        // fixed supply, or the mean of the varying one
  double supply_swing_Pa = 0.0;  // varying: triangle wave +-swing about supply_Pa ...
  double supply_period_s = 0.0;  // ... of this period, starting at the top
  ReferenceModel reference = ReferenceModel::kDesigned;
  std::optional<double> thesis_pct;  // the thesis's mean %RSRE for this case, where printed
};

struct LffcOptions {
  double temperature_degC = thesis::kClosedLoopOil_degC;
  double transient_s = 0.5;        // start transient left out of the figures
  double end_margin_rad = 0.5 * thesis::kDegree_rad;  // constant cases stop this short of the far stop
  double near_null_fraction = 0.2;  // sinusoids: |w_d| below this fraction of the peak is not evaluated
  double in_zone_fraction = 0.9;    // in_zone rule
  double tip_link_length_m = 1.2;   // tip of the arm from the pivot C, for the vertical error: twice
                                    // the rig's 0.6 m centre of mass (a uniform link; the thesis
                                    // prints no length)
  std::uint64_t seed = 1;

  Expected<void> Validate() const;
};

// One sample per control period.
struct LffcTrace {
  std::vector<double> t_s, desired_rad_s, measured_rad_s, desired_angle_rad, measured_angle_rad;
  std::vector<double> supply_Pa, blank_Pa, dp_Pa, flow_desired_m3_per_s, spool_command_m, spool_m, rsre_pct;
  std::vector<char> in_zone, evaluated;
};

struct LffcResult {
  LffcCase spec;
  double mean_rsre_pct = 0.0;      // over the evaluated periods
  double max_rsre_pct = 0.0;
  int evaluated_periods = 0;
  double in_zone_fraction = 0.0;   // of the evaluated periods
  bool in_zone = false;            // in_zone_fraction >= options.in_zone_fraction
  double drift_rad = 0.0;          // measured - desired angle at the end of the run
  double tip_error_m = 0.0;        // max |L (sin theta - sin theta_d)| over the run
  LffcTrace trace;
};

// The thesis's matrix (thesis_results.h): 24 constant-velocity cases (velocity-major within each
// supply), the 3 sinusoids at 5.17 MPa (and the same with eq 5.11's reference model, beyond the
// thesis), and 0.1 and 0.2 rad/s under a supply swinging 4.14 .. 6.21 MPa (a 4 s triangle) with
// each reference model.
std::vector<LffcCase> ThesisLffcMatrix();

// Runs one case, noise stream `stream`. Precondition: the controller's structs are usable.
LffcResult RunLffcCase(const sim::Rig& rig, const vm_feedforward_controller& controller, const LffcCase& spec,
                       const LffcOptions& options, std::uint64_t stream);

// Runs every case (case i on stream i). kUsage when the options are out of range.
Expected<std::vector<LffcResult>> RunLffcMatrix(const sim::Rig& rig, const vm_feedforward_controller& controller,
                                                const std::vector<LffcCase>& cases, const LffcOptions& options);

}  // namespace valvemap::proof
