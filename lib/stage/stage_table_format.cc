#include "stage/stage_table_format.h"

#include <cmath>
#include <cstdio>

namespace valvemap::stage {

std::string WithInterval(double value, double se, double half_width_95, const std::string& unit) {
  return WithUnit(value, unit, 5) + " +- " + WithUnit(se, unit, 2) + " (95 % CI " +
         WithUnit(value - half_width_95, "", 4) + " .. " + WithUnit(value + half_width_95, unit, 4) + ")";
}

std::string ParameterWithInterval(const ResponseFit& fit, std::size_t i, const std::string& unit) {
  const double value = fit.parameters[i];
  if (fit.on_bound[i]) return WithUnit(value, unit, 5) + " (on its bound: no linear interval)";
  if (!fit.uncertainty) return WithUnit(value, unit, 5);
  return WithInterval(value, fit.uncertainty->standard_errors[i], fit.uncertainty->half_width_95[i], unit);
}

std::string GainLawLine(const GainLaw& law) {
  if (!law.separable) {
    return law.note + "\n  K_p = " +
           WithInterval(law.gain_Pa_per_V, law.gain_se_Pa_per_V, law.gain_half_width_95_Pa_per_V, "Pa/V") + ", dof " +
           WithUnit(law.dof, "", 4) + "\n";
  }
  return "gain law: a = " + WithInterval(law.slope_per_V, law.slope_se_per_V, law.slope_half_width_95_per_V, "1/V") +
         ", b = " +
         WithInterval(law.offset_Pa_per_V, law.offset_se_Pa_per_V, law.offset_half_width_95_Pa_per_V, "Pa/V") +
         ", dof " + WithUnit(law.dof, "", 4) + "\n";
}

std::string UncertaintyLine(const ResponseFit& fit) {
  if (!fit.uncertainty) return "  standard errors: none (the covariance could not be formed)\n";
  const ParameterCovariance& u = *fit.uncertainty;
  std::string line = "  standard errors: whitened Gauss-Newton covariance, " + WithUnit(u.samples, "samples", 6) +
                     ", dof " + WithUnit(u.dof, "", 5);
  if (u.variance_inflation > 1.0) {
    line += "; residuals correlated: variance x " + WithUnit(u.variance_inflation, "", 3) + " (effective sample size " +
            WithUnit(u.effective_samples, "", 5) + ")";
  }
  return line + "\n";
}

std::string Polynomial(const std::vector<double>& coefficients, const std::string& variable, int digits) {
  std::string text;
  for (std::size_t i = 0; i < coefficients.size(); ++i) {
    const double c = coefficients[i];
    const std::size_t power = coefficients.size() - 1 - i;
    text += i == 0 ? (c < 0 ? "-" : "") : (c < 0 ? " - " : " + ");
    text += WithUnit(std::abs(c), "", digits);
    if (power > 0) text.append(" ").append(variable);
    if (power > 1) text.append("^").append(std::to_string(power));
  }
  return text;
}

}  // namespace valvemap::stage
