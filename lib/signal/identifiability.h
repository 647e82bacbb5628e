// Whether a least-squares fit's data determine its parameters, from the singular values of the
// scaled Jacobian: J with each column multiplied by its parameter's scale (a typical magnitude,
// or the fit's own scaled units), so that a singular value compares a unit change of every
// parameter. One check serves every fit of the toolkit (the valve map, the stage fits).
#pragma once

#include <Eigen/Core>
#include <string>
#include <vector>

namespace valvemap {

// The singular values of the scaled Jacobian are known to ~sqrt(machine epsilon) of the largest
// (they come from J^T J); a direction below 1e-7 of the largest moves the cost by less than
// the data's rounding and is reported as not determined by the data.
inline constexpr double kMinReciprocalCondition = 1e-7;

struct Identifiability {
  std::vector<double> singular_values;  // of the scaled Jacobian, descending
  double reciprocal_condition = 0.0;    // smallest / largest
  bool identifiable = false;
  // The weak direction(s) in the names given, e.g. "+0.71 C3 -0.70 C6" (scaled); "; " between
  // several; empty when identifiable.
  std::string unidentifiable;
  // The weakest direction (unit length, scaled, its largest component positive), one entry per
  // parameter given.
  std::vector<double> weakest;
};

// Checks J^T J of the scaled Jacobian (n x n, symmetric; n = names.size() >= 1) over the
// parameters `names`. Components below 0.1 are left out of the direction text.
Identifiability CheckIdentifiability(const Eigen::MatrixXd& scaled_jtj, const std::vector<std::string>& names);

}  // namespace valvemap
