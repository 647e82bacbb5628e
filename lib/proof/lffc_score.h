// How a closed-loop LFFC run is judged (thesis Sec. 5.5; the thesis states no filter or window,
// these rules are this toolkit's). One function serves the live runs of lffc_run.h and recorded
// runs read from a log (`valvesim score-lffc`), so both read the same figures from the same record:
//  - angular velocities, measured and desired: centred least-squares slope of the angle over 0.2 s
//    (angular_velocity.h), the same filter on both, so its gain (0.35 % low at 0.3 Hz) cancels;
//  - %RSRE per period: 100 |w - w_d| / |w_d| (eq 3.15 with the desired velocity as the reference:
//    a stalled arm reads 100 %, not infinity);
//  - evaluated periods: after the start transient (the first 0.5 s), where the slope's window lies
//    inside the record, while the arm is more than the end margin (0.5 deg) from either stop, and
//    where |w_d| >= 20 % of its peak over the record (the thesis zeroed the near-null values;
//    a constant-velocity run's peak is its velocity);
//  - in zone: the runtime's in_zone flag, as the controller reported it, holds for >= 90 % of the
//    evaluated periods;
//  - drift: mean of theta - theta_d over the last 0.1 s; tip vertical error: max over the record of
//    L |sin theta - sin theta_d|.
#pragma once

#include <span>
#include <vector>

#include "proof/angular_velocity.h"

namespace valvemap::proof {

struct LffcScoringRules {
  double transient_s = 0.5;
  double end_margin_rad = 0.0;  // distance from either stop below which nothing is evaluated
  double theta_min_rad = 0.0;   // the arm's range of motion (its end stops)
  double theta_max_rad = 0.0;
  double near_null_fraction = 0.2;
  double in_zone_fraction = 0.9;
  double tip_link_length_m = 1.2;
  double half_window_s = kVelocityHalfWindow_s;
  double drift_window_s = 0.1;
};

// The figures of one run.
struct LffcScore {
  double mean_rsre_pct = 0.0;  // over the evaluated periods
  double max_rsre_pct = 0.0;
  int evaluated_periods = 0;
  double in_zone_fraction = 0.0;  // of the evaluated periods (0 when no flags were recorded)
  bool in_zone = false;           // in_zone_fraction >= rules.in_zone_fraction
  double drift_rad = 0.0;         // measured - desired angle at the end of the run
  double tip_error_m = 0.0;       // max |L (sin theta - sin theta_d)| over the run
};

// Per-period values behind the figures.
struct LffcScoreTrace {
  std::vector<double> desired_rad_s, measured_rad_s, rsre_pct;
  std::vector<char> evaluated;
};

// Scores a run sampled every t_s[1] - t_s[0] (uniform): desired and measured arm angle [rad],
// in_zone flags (0/1 per period, or empty when the log has none). Fills `trace` when given.
// Precondition: equal sizes (in_zone empty or alike), at least 2 samples, t_s increasing.
LffcScore ScoreLffcRecord(std::span<const double> t_s, std::span<const double> desired_angle_rad,
                          std::span<const double> measured_angle_rad, std::span<const char> in_zone,
                          const LffcScoringRules& rules, LffcScoreTrace* trace = nullptr);

}  // namespace valvemap::proof
