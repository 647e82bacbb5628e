// Identification of the arm's kinematics from recordings of the arm moving over its range, with
// an RVDT on the boom pivot (theta) and an LVDT on the actuator (its extension), as the thesis
// verified eqs 4.11 and 4.21 (Sec. 4.1-4.2, Figs. 4.5-4.6).
//
// Model: the LVDT reads l_AB(theta - offset) - lvdt_zero, with l_AB of eq 4.11 in l_BC and l_AC,
// offset = theta - theta* (eq 4.2) and lvdt_zero the actuator's pin-to-pin length at zero
// extension. Four parameters, fitted by least squares (Ceres, autodiff) on the angle residual of
// eq 4.11 inverted (the LVDT, the quieter instrument, as the regressor), from an algebraic start: with l_AB^2 = l_BC^2
// + l_AC^2 + 2 l_BC l_AC sin theta* (law of cosines in triangle ABC, the square of eq 4.11), (cyl + zero)^2 is linear
// in zero, a constant, sin theta and cos theta, solved as a linear least-squares problem.
//
// What the data determine:
//  - l_BC and l_AC enter eq 4.11 (and eqs 4.17-4.21) only through l_BC^2 + l_AC^2 and
//    l_BC l_AC: swapped they give the same l_AB(theta) and the same velocities. No recording can
//    tell which is which; ArmFitOptions::longer_link says which is the longer.
//  - The rest is the shared singular-value check of the scaled Jacobian (signal/identifiability.h)
//    and the Gauss-Newton covariance (signal/parameter_covariance.h). Over the arm's 47 deg the
//    four parameters' effects on the angle are nearly collinear: a parameter is reported as
//    determined only when its 95 % interval lies within determined_fraction of its scale (lengths:
//    their value; the angle offset: 1 rad). The weakest combination is named in the parameters'
//    words with the RMS change of l_AB it makes.
//
// The velocity check (Fig. 4.6): the actuator velocity predicted by eq 4.21 from the
// differentiated RVDT angle against the differentiated LVDT (signal/centred_slope.h), as fit %
// (stage/fit_quality.h). SI throughout: m, rad, s.
#pragma once

#include <array>
#include <optional>
#include <string>
#include <vector>

#include "base/error.h"
#include "base/summary.h"
#include "signal/identifiability.h"
#include "signal/parameter_covariance.h"
#include "stage/fit_quality.h"

namespace valvemap {

// One recording: uniformly sampled arm angle (RVDT) and actuator extension (cylinder LVDT).
struct ArmRecording {
  std::string name;  // file, for messages and the figure
  double ts_s = 0.0;
  std::vector<double> theta_rad;
  std::vector<double> cylinder_m;
};

// Which of the two symmetric links is the longer (see above); the recordings cannot say.
enum class LongerLink { kAc, kBc };

struct ArmFitOptions {
  LongerLink longer_link = LongerLink::kAc;
  // A parameter is determined when its 95 % half width is at most this fraction of its scale.
  double determined_fraction = 0.01;
  // Half window of the centred slopes for the velocity check [samples].
  int slope_half_window = 10;
  // The range of motion written with the geometry [rad]; absent: the recorded extremes.
  std::optional<std::array<double, 2>> range_rad;
  int max_iterations = 100;  // Ceres trust-region iterations per start

  // kUsage error naming the option.
  Expected<void> Validate() const;
};

// One fitted parameter. `value` is always the least-squares estimate (the geometry together
// reproduces l_AB(theta): the controller's kinematics need it whole); standard_error and
// half_width_95 are present only when the data determine the parameter on its own.
struct ArmParameterEstimate {
  std::string name;   // document field, with its unit: "l_bc_m"
  std::string label;  // in the thesis's words: "l_BC"
  double value = 0.0;
  double scale = 0.0;  // for the determined check and the scaled Jacobian
  std::optional<double> standard_error;
  std::optional<double> half_width_95;
  bool determined = false;
  // The 95 % half width relative to the scale, also when not determined (0 when not computable).
  double relative_half_width_95 = 0.0;
};

// Index of each parameter in ArmFit::parameters.
enum ArmParameterIndex { kLbc = 0, kLac = 1, kLvdtZero = 2, kAngleOffset = 3 };

// Predicted and measured actuator velocities of one recording (Fig. 4.6).
struct ArmVelocityTrace {
  std::string name;
  double ts_s = 0.0;
  std::vector<double> measured_m_per_s;   // differentiated LVDT
  std::vector<double> predicted_m_per_s;  // eq 4.21 from the differentiated RVDT
  FitQuality quality;                     // of predicted against measured
};

struct ArmFit {
  std::array<ArmParameterEstimate, 4> parameters;  // l_BC, l_AC, LVDT zero, angle offset
  Identifiability identifiability;                 // over the four, scaled
  std::optional<ParameterCovariance> uncertainty;  // when identifiable
  // The weakest direction of the scaled Jacobian, e.g. "+0.75 l_AC +0.50 LVDT zero -0.38 l_BC
  // -0.21 angle offset", and the RMS change of the predicted angle [rad] over the recordings that
  // moving along it by determined_fraction of the parameters' scales makes.
  std::string weakest_combination;
  double weakest_rms_change_rad = 0.0;
  double theta_min_rad = 0.0, theta_max_rad = 0.0;  // range written with the geometry
  bool range_from_recordings = true;
  double recorded_min_rad = 0.0, recorded_max_rad = 0.0;
  double angle_rms_rad = 0.0;  // RVDT residual against eq 4.11 inverted at the LVDT's lengths
  std::size_t samples = 0;
  FitQuality velocity;  // pooled over the recordings
  std::vector<ArmVelocityTrace> traces;
  // Ceres' outcome for the best start (signal/ceres_summary.h); costs half the sum of squared
  // angle residuals [rad^2].
  Summary summary;
  // The parameters the data do not determine, by label, "l_AC, LVDT zero"; empty when none.
  std::string Undetermined() const;
};

// kBadInput when a recording has fewer than 8 samples, sizes differ, a value is not finite, or
// the angles span less than 1 deg ("<file>: ..."); kUsage for invalid options.
Expected<ArmFit> FitArmKinematics(const std::vector<ArmRecording>& recordings, const ArmFitOptions& options = {});

}  // namespace valvemap
