// Numbers as the stage tables print them (sysid's tables; five significant digits, WithUnit of
// base/number_text.h): a polynomial,
// a fitted parameter with its standard error and 95 % interval, the gain law's and the standard
// errors' lines.
#pragma once

#include <string>
#include <vector>

#include "base/number_text.h"
#include "stage/gain_law.h"
#include "stage/response_fit.h"

namespace valvemap::stage {

// "0.2174 s^3 + 1.821e+04 s^2 + 3.637e+06 s + 7.44e+05": coefficients in descending powers of
// `variable`, signs folded into the operators.
std::string Polynomial(const std::vector<double>& coefficients, const std::string& variable, int digits = 5);

// "1.23 +- 0.04 s (95 % CI 1.15 .. 1.31 s)": a value, its standard error and 95 % interval.
std::string WithInterval(double value, double se, double half_width_95, const std::string& unit);

// Parameter i of a response fit as a table shows it: WithInterval when the fit has its
// covariance, "0 s (on its bound: no linear interval)" for a parameter the solve left on a bound
// (ResponseFit::on_bound), the value alone otherwise.
std::string ParameterWithInterval(const ResponseFit& fit, std::size_t i, const std::string& unit);

// The gain law's line of a table: "gain law: a = ... 1/V +- ... (95 % CI ...), b = ..., dof N",
// or, not separable, its note (stage/gain_law.h) and K_p with its error and interval.
std::string GainLawLine(const GainLaw& law);

// The standard errors' line of a table: the route, samples, residual-correlation inflation, dof.
std::string UncertaintyLine(const ResponseFit& fit);

}  // namespace valvemap::stage
