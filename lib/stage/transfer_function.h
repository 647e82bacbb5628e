// Continuous-time SISO transfer functions G(s) = N(s) / D(s), coefficients in descending powers
// of s, SI units of whatever the model maps (e.g. m/V for the valve plant). Plain value type.
#pragma once

#include <complex>
#include <vector>

namespace valvemap {

struct TransferFunction {
  std::vector<double> numerator;    // descending powers of s
  std::vector<double> denominator;  // descending powers of s, leading coefficient non-zero

  // G(0) = N(0) / D(0); infinite when D(0) = 0.
  double DcGain() const;
  // Roots of D (poles) and of N (zeros), rad/s, sorted by real part descending (slowest first).
  std::vector<std::complex<double>> Poles() const;
  std::vector<std::complex<double>> Zeros() const;
  // Degree of D.
  int order() const { return static_cast<int>(denominator.size()) - 1; }
  // True when every pole has a negative real part.
  bool IsStable() const;
};

// G1 G2 (series connection).
TransferFunction Multiply(const TransferFunction& g1, const TransferFunction& g2);

// Product of two polynomials in descending powers.
std::vector<double> MultiplyPolynomials(const std::vector<double>& p, const std::vector<double>& q);

// Roots of a polynomial in descending powers (leading zeros skipped), by the eigenvalues of its
// companion matrix (Eigen), sorted by real part descending.
std::vector<std::complex<double>> PolynomialRoots(const std::vector<double>& coefficients);

// The pole with the largest real part (the slowest mode of a stable system), rad/s.
std::complex<double> DominantPole(const TransferFunction& g);

}  // namespace valvemap
