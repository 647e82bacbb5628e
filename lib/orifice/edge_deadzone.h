// Where a metering edge starts to pass flow (its deadzone, thesis Sec. 5.3: "a positive deadzone
// was inherent to the valve map"), estimated from the operating points of that edge.
//
// Method: through the edge's first opening the flow follows the orifice law (eq 3.2) with an
// area linear in the opening past the deadzone x0, A = w (x - x0):
//   k(x) = Q / sqrt(dP) = Cd w sqrt(2 / rho) (x - x0) = a + b x,   x0 = -a / b.
// Per spool position (points grouped as the fit groups them) k is the mean of Q / sqrt(dP); a
// straight line by ordinary least squares through the kDeadzonePositions lowest positions held
// for at least kDeadzoneMinSamples samples (fewer are the spool passing through, or a meter
// spike at an opening whose flow reads 0) gives a and b, and x0 its zero crossing. Standard error by the delta method
// on the line's covariance s^2 (X^T X)^-1 with s^2 = sum of squared residuals / (n - 2):
//   var(x0) = (var(a) + x0^2 var(b) + 2 x0 cov(a, b)) / b^2.
// It measures the opening where the flow the data can see starts: with a flow meter whose
// resolution hides the first openings (thesis Fig. 3.3 note) that is the first opening the meter
// resolves, not the geometric overlap. SI: x m, dP Pa, Q m^3/s.
#pragma once

#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "orifice/flow_points.h"
#include "orifice/spool_groups.h"

namespace valvemap {

inline constexpr std::size_t kDeadzonePositions = 3;
inline constexpr std::size_t kDeadzoneMinSamples = 10;

struct EdgeDeadzone {
  bool available = false;
  std::string note;                     // why not available
  double opening_m = 0.0;               // x0, in the points' |x|
  double stderr_m = 0.0;                // standard error of x0
  std::vector<double> x_m;              // the spool positions used (group means), ascending
  std::vector<double> k_m3_per_s_Pa05;  // mean Q / sqrt(dP) at each
};

// From `points` (|x| > 0, dP > 0, Q > 0) grouped into spool positions by `groups`
// (GroupSpoolPositions of points.x_m; the fit's own, OrificeFit::groups, where there is one).
// Not available (with a note) with fewer than kDeadzonePositions such positions or a k that does
// not rise with x over them.
EdgeDeadzone EstimateEdgeDeadzone(const FlowPoints& points, const SpoolGroups& groups);

// {"opening_m", "stderr_m", "method", "spool_positions_m", "flow_per_root_pressure_m3_per_s_Pa05"}
// or {"opening_m": null, "note"} when not available.
nlohmann::ordered_json DeadzoneJson(const EdgeDeadzone& deadzone);

// One line for the fit table: "deadzone  x0 = 1.274 mm +- 0.012 mm (...)".
std::string DeadzoneLine(const EdgeDeadzone& deadzone);

}  // namespace valvemap
