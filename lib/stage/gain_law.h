// The primary stage's gain law K_p(Ps) = a Ps + b (eq 2.17) as fitted from runs at several
// supply pressures, and what the runs determine of it: a and b need two or more supply
// settings; from one, only K_p at that pressure is determined (the shared singular-value check,
// signal/identifiability.h, on the law's design matrix over the settings).
#pragma once

#include <span>
#include <string>
#include <vector>

#include "signal/identifiability.h"

namespace valvemap {

// Supply readings within 2 % of each other are one regulator setting: the thesis's settings
// (3.45, 4.48, 5.17, 6.89 MPa, Secs. 2.2.1-2.2.2) are 15 % or more apart, and one setting's
// record means scatter by ~0.01 % with the ripple and noise of the ps transducer. A law through
// readings of one setting fits that scatter, not the valve.
inline constexpr double kSameSupplyFraction = 0.02;

struct GainLaw {
  // a and b are determined (two or more supply settings).
  bool separable = true;
  // Held from a given law (sysid step --gain-law): not fitted here, errors 0, no interval.
  bool held = false;
  double slope_per_V = 0.0;      // a
  double offset_Pa_per_V = 0.0;  // b
  double slope_se_per_V = 0.0;   // standard errors (signal/parameter_covariance.h)
  double offset_se_Pa_per_V = 0.0;
  double slope_half_width_95_per_V = 0.0;  // 95 % interval: estimate +- this
  double offset_half_width_95_Pa_per_V = 0.0;
  double dof = 0.0;        // degrees of freedom of the intervals
  double r_squared = 0.0;  // of the line through per-run gains (static fit)
  // Not separable: the gain at the one tested supply pressure, with its error and interval.
  double supply_Pa = 0.0;
  double gain_Pa_per_V = 0.0;
  double gain_se_Pa_per_V = 0.0;
  double gain_half_width_95_Pa_per_V = 0.0;
  std::string note;  // NotSeparableText
};

// Each reading replaced by the mean of its setting (readings within kSameSupplyFraction of the
// setting's first reading, in the order given). Size as given.
std::vector<double> SupplySettings(std::span<const double> supplies_Pa);

// The shared check on the design matrix [Ps / Ps_mean, 1] of the law over the runs' supply
// settings (a scaled by Ps_mean / K, b by K: both in units of the gain), names "a" and "b".
// Not identifiable when all runs share one setting. Precondition: at least one supply.
Identifiability GainLawIdentifiability(std::span<const double> supplies_Pa);

// The statement of a not separable law, in the tool's number format (3 significant digits):
// "a and b are not separable: every <run_kind> is at Ps = 4.48 MPa; K_p(4.48 MPa) = 1.94e+05 Pa/V
// is determined".
std::string NotSeparableText(const std::string& run_kind, double supply_Pa, double gain_Pa_per_V);

}  // namespace valvemap
