// ARX baseline: A(q) y(t) = B(q) u(t - nk) + c + e(t), discrete time, with
//   A(q) = 1 + a1 q^-1 + ... + a_na q^-na,  B(q) = b1 + b2 q^-1 + ... + b_nb q^-(nb-1),
// fitted by linear least squares on the one-step prediction (Eigen QR), and evaluated, like the
// process models, by SIMULATION: the recursion runs on its own outputs from the record start.
#pragma once

#include <complex>
#include <span>
#include <string>
#include <vector>

#include "base/error.h"

namespace valvemap {

struct ArxOrders {
  int na = 0;  // output lags
  int nb = 0;  // input coefficients
  int nk = 0;  // input delay [samples]
};

// Parses "arx:na,nb,nk" (e.g. "arx:3,2,1"); kUsage error otherwise.
Expected<ArxOrders> ArxOrdersFromString(const std::string& text);

struct ArxModel {
  ArxOrders orders;
  std::vector<double> a;                // a1..a_na
  std::vector<double> b;                // b1..b_nb
  double constant = 0.0;                // c (output unit)
  std::vector<double> standard_errors;  // of [a, b, c], from the least-squares covariance
  double one_step_rms = 0.0;            // prediction RMS on the estimation data

  // Free-run simulation over the whole of u: the first max(na, nk + nb - 1) outputs are taken
  // from `y_initial` (the measured record), the rest from the model's own outputs.
  std::vector<double> Simulate(std::span<const double> u, std::span<const double> y_initial) const;
  // Roots of A(z) (discrete poles).
  std::vector<std::complex<double>> Poles() const;
};

// Fits on samples [0, u.size()). kBadInput when there are not more samples than unknowns or the
// input is flat.
Expected<ArxModel> FitArx(std::span<const double> u, std::span<const double> y, const ArxOrders& orders,
                          bool with_constant);

}  // namespace valvemap
