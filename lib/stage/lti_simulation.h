// Simulation of a continuous-time LTI model driven by a sampled input, by exact (zero-order-hold)
// discretisation: the input is held constant between samples, the state is propagated with the
// matrix exponential (Eigen unsupported/MatrixFunctions), so no derivative of the data is taken.
// A dead time that is not a whole number of samples is exact too (modified z-transform: the hold
// interval is split at the delayed switching instant).
#pragma once

#include <Eigen/Dense>
#include <optional>
#include <span>
#include <vector>

#include "stage/transfer_function.h"

namespace valvemap {

// x[k+1] = phi x[k] + gamma_late u[k-n] + gamma_early u[k-n-1];  y[k] = c x[k] + d u(kT - delay),
// with n = floor(delay / T) and the fraction f = delay / T - n splitting each hold interval.
struct DiscreteSystem {
  Eigen::MatrixXd phi;
  Eigen::VectorXd gamma_late;   // input applied during the last (1 - f) T of the interval
  Eigen::VectorXd gamma_early;  // input applied during the first f T (zero when f = 0)
  Eigen::RowVectorXd c;
  double d = 0.0;
  Eigen::VectorXd steady_state_per_input;  // -A^-1 B: the state at rest for a unit input
  int delay_samples = 0;                   // n
  bool fractional = false;                 // f > 0
};

// Discretises `g` (proper, stable or not) for sample period `ts_s` [s] and dead time
// `delay_s` [s] >= 0. Programmer error when g is improper or ts_s <= 0.
DiscreteSystem DiscretiseZoh(const TransferFunction& g, double ts_s, double delay_s = 0.0);

// Response of `g` to `u` (samples every `ts_s`), starting at rest at the input level
// `rest_input` (default u[0]; state -A^-1 B rest and u(t < 0) = rest) when A is invertible, else
// from zero state. On a measured, noisy input give the mean level before the test: a noise spike
// in u[0] would start a slow system far from rest. Output has the size of u, in the unit of g
// times the unit of u.
std::vector<double> SimulateResponse(const TransferFunction& g, std::span<const double> u, double ts_s,
                                     double delay_s = 0.0, std::optional<double> rest_input = std::nullopt);
std::vector<double> SimulateResponse(const DiscreteSystem& system, std::span<const double> u,
                                     std::optional<double> rest_input = std::nullopt);
// The same written into `y` (caller-owned, y.size() == u.size()), for fits that simulate
// thousands of times: no allocation per simulation.
void SimulateResponse(const DiscreteSystem& system, std::span<const double> u, std::span<double> y,
                      std::optional<double> rest_input = std::nullopt);

}  // namespace valvemap
