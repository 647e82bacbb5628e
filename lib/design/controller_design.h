// Design of the model-reference spool controller (thesis Sec. 2.3, Fig. 2.30) from the valve's
// corner plants (eqs 2.37-2.38):
//  1. reference plant: the corners' denominator with a mid-range gain (geometric mean of the
//     corner gains unless given; the thesis chose 6000);
//  2. loop gain P [V/m] of the proportional reference loop, chosen so that the loop's dominant
//     closed-loop pole is `pole_rad_s` (thesis: -18.4 rad/s gives P ~ 10000) unless given;
//  3. reduced reference model (eq 2.39): the closed loop with its fastest pole dropped and its
//     DC gain kept;
//  4. optional integrator (thesis future work 1): the reference model gets unit DC gain (type-1
//     reference loop) and the spool loop integral action;
//  5. exact ZOH discretisation of the reference model at the control period;
//  6. the spool loop's proportional gain [V/m]: unless given, the largest gain for which the
//     loop around every corner plant keeps real poles (no overshoot, thesis Fig. 2.31-2.33);
//  7. at every corner: closed-loop poles of the spool loop, and the dominant pole and settling
//     time of the whole controller, command -> reference model -> spool loop -> spool.
#pragma once

#include <complex>
#include <optional>
#include <string>
#include <vector>

#include "base/error.h"
#include "base/summary.h"
#include "design/thesis_controller.h"
#include "stage/lti_simulation.h"
#include "stage/thesis_parameters.h"
#include "stage/transfer_function.h"

namespace valvemap {

// A linear plant voltage -> spool position [m/V] at one operating corner.
struct DesignCorner {
  std::string name;
  TransferFunction plant;
};

struct ControllerDesignOptions {
  double pole_rad_s = thesis::kReferenceDominantPole_rad_s;  // target dominant pole (< 0)
  double period_s = thesis::kControlPeriod_s;                // control period (> 0)
  bool integrator = false;
  std::optional<double> reference_plant_gain;              // numerator of the reference plant
  std::optional<double> loop_gain_V_per_m;                 // P of the reference loop
  std::optional<double> spool_gain_V_per_m;                // P of the spool loop
  double voltage_limit_V = thesis::kPrimaryLinearRange_V;  // +- output limit

  // kBadInput error naming the option when a value is out of range.
  Expected<void> Validate() const;
};

// Poles sorted slowest first (largest real part), rad/s.
using Poles = std::vector<std::complex<double>>;

struct CornerAnalysis {
  std::string name;
  TransferFunction plant;
  Poles spool_loop_poles;            // closed spool loop around this plant
  TransferFunction overall;          // command -> spool, through the reference model
  double dominant_pole_rad_s = 0.0;  // real part of the slowest pole of `overall`
  double settling_time_s = 0.0;      // 2 % settling of `overall`'s step response
  double steady_state_ratio = 0.0;   // overall DC gain: spool / command at rest
};

struct ControllerDesign {
  ControllerDesignOptions options;
  double reference_plant_gain = 0.0;
  bool reference_plant_gain_given = false;
  TransferFunction reference_plant;
  double loop_gain_V_per_m = 0.0;
  bool loop_gain_given = false;
  TransferFunction reference_loop;  // full closed loop, P G_ref / (1 + P G_ref)
  Poles reference_loop_poles;
  double reference_loop_settling_time_s = 0.0;
  TransferFunction reference_model;  // reduced (eq 2.39 form), monic denominator
  Poles reference_model_poles;
  std::complex<double> dropped_pole;
  double reference_model_settling_time_s = 0.0;
  DiscreteSystem discrete;  // reference model, ZOH at options.period_s
  double spool_gain_V_per_m = 0.0;
  bool spool_gain_given = false;
  double spool_integral_V_per_m_s = 0.0;
  std::vector<CornerAnalysis> corners;
  // The spool's speed at the voltage limit [m/s] (SpoolSlewRate_m_per_s of the plant document;
  // the corners do not carry it): what bounds a reversal's crossing of the overlap. Absent when
  // the plant document lacks the stage models.
  std::optional<double> slew_rate_m_per_s;
  // converged: every loop stable and the design complete; numerically_impossible: the reason
  // (an unstable reference or corner loop, a complex fastest pole, no overshoot-free spool
  // gain), the fields above filled as far as the design got (for inspection). No iterations.
  Summary summary;
};

// The design above. kBadInput when the options or the corners are not usable (fewer than one,
// non-constant numerators, improper, unstable open loop) or the target pole cannot be reached
// with P > 0. A design that comes out numerically impossible (see `summary`) is returned, not
// an error.
Expected<ControllerDesign> DesignController(const std::vector<DesignCorner>& corners,
                                            const ControllerDesignOptions& options);

}  // namespace valvemap
