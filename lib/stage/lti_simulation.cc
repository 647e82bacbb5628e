#include "stage/lti_simulation.h"

#include <cmath>
#include <unsupported/Eigen/MatrixFunctions>

#include "base/error.h"

namespace valvemap {
namespace {

struct StateSpace {
  Eigen::MatrixXd a;
  Eigen::VectorXd b;
  Eigen::RowVectorXd c;
  double d = 0.0;
};

// Controllable canonical form of a proper transfer function.
StateSpace ToStateSpace(const TransferFunction& g) {
  const std::size_t n = g.denominator.size() - 1;
  VALVEMAP_CHECK(g.denominator.front() != 0.0 && g.numerator.size() <= n + 1);
  const double lead = g.denominator.front();
  std::vector<double> num(n + 1 - g.numerator.size(), 0.0);
  for (double coefficient : g.numerator) num.push_back(coefficient / lead);
  StateSpace ss;
  const auto size = static_cast<Eigen::Index>(n);
  ss.a = Eigen::MatrixXd::Zero(size, size);
  ss.b = Eigen::VectorXd::Zero(size);
  ss.c = Eigen::RowVectorXd::Zero(size);
  ss.d = num[0];
  if (n == 0) return ss;
  for (std::size_t j = 0; j < n; ++j) {
    const double a_j = g.denominator[j + 1] / lead;
    ss.a(0, static_cast<Eigen::Index>(j)) = -a_j;
    ss.c(static_cast<Eigen::Index>(j)) = num[j + 1] - a_j * ss.d;
  }
  for (Eigen::Index i = 1; i < size; ++i) ss.a(i, i - 1) = 1.0;
  ss.b(0) = 1.0;
  return ss;
}

// [exp(A h), integral_0^h exp(A s) ds B] from one exponential of the augmented matrix.
std::pair<Eigen::MatrixXd, Eigen::VectorXd> HoldStep(const StateSpace& ss, double h) {
  const Eigen::Index n = ss.a.rows();
  Eigen::MatrixXd augmented = Eigen::MatrixXd::Zero(n + 1, n + 1);
  augmented.topLeftCorner(n, n) = ss.a * h;
  augmented.topRightCorner(n, 1) = ss.b * h;
  const Eigen::MatrixXd exponential = augmented.exp();
  return {exponential.topLeftCorner(n, n), exponential.topRightCorner(n, 1)};
}

}  // namespace

DiscreteSystem DiscretiseZoh(const TransferFunction& g, double ts_s, double delay_s) {
  VALVEMAP_CHECK(ts_s > 0.0 && delay_s >= 0.0);
  const StateSpace ss = ToStateSpace(g);
  const Eigen::Index n = ss.a.rows();
  DiscreteSystem system;
  system.c = ss.c;
  system.d = ss.d;
  const double samples = delay_s / ts_s;
  system.delay_samples = static_cast<int>(std::floor(samples));
  const double fraction = samples - system.delay_samples;
  system.fractional = fraction > 1e-12;
  if (n == 0) {
    system.phi.resize(0, 0);
    system.gamma_late.resize(0);
    system.gamma_early.resize(0);
    system.steady_state_per_input.resize(0);
    return system;
  }
  const auto [phi, gamma] = HoldStep(ss, ts_s);
  system.phi = phi;
  if (system.fractional) {
    const auto [phi_late, gamma_late] = HoldStep(ss, (1.0 - fraction) * ts_s);
    const auto [phi_early, gamma_early] = HoldStep(ss, fraction * ts_s);
    system.gamma_late = gamma_late;
    system.gamma_early = phi_late * gamma_early;
  } else {
    system.gamma_late = gamma;
    system.gamma_early = Eigen::VectorXd::Zero(n);
  }
  const Eigen::FullPivLU<Eigen::MatrixXd> lu(ss.a);
  system.steady_state_per_input = lu.isInvertible() ? Eigen::VectorXd(-lu.solve(ss.b)) : Eigen::VectorXd::Zero(n);
  return system;
}

namespace {

// The recursion with fixed-size matrices for the orders the stage models have (N > 0), or
// dynamic ones (N = Eigen::Dynamic): fixed sizes make the 1e5-sample fits several times faster.
template <int N>
void Propagate(const DiscreteSystem& system, std::span<const double> u, double rest, std::span<double> y) {
  using Vector = Eigen::Matrix<double, N, 1>;
  const Eigen::Matrix<double, N, N> phi = system.phi;
  const Vector late = system.gamma_late, early = system.gamma_early;
  const Eigen::Matrix<double, 1, N> c = system.c;
  const auto input = [&](long k) { return k < 0 ? rest : u[static_cast<std::size_t>(k)]; };
  const long lag = system.delay_samples;
  Vector x = system.steady_state_per_input * rest;
  for (long k = 0; k < static_cast<long>(u.size()); ++k) {
    const double u_early = input(k - lag - 1), u_late = input(k - lag);
    y[static_cast<std::size_t>(k)] = c.dot(x) + system.d * (system.fractional ? u_early : u_late);
    Vector next = phi * x + late * u_late;
    if (system.fractional) next += early * u_early;
    x = next;
  }
}

}  // namespace

std::vector<double> SimulateResponse(const DiscreteSystem& system, std::span<const double> u,
                                     std::optional<double> rest_input) {
  std::vector<double> y(u.size());
  SimulateResponse(system, u, y, rest_input);
  return y;
}

void SimulateResponse(const DiscreteSystem& system, std::span<const double> u, std::span<double> y,
                      std::optional<double> rest_input) {
  VALVEMAP_CHECK(y.size() == u.size());
  if (u.empty()) return;
  const double rest = rest_input.value_or(u[0]);
  switch (system.phi.rows()) {
    case 0: {  // static gain
      const long lag = system.delay_samples + (system.fractional ? 1 : 0);
      for (long k = 0; k < static_cast<long>(u.size()); ++k) {
        y[static_cast<std::size_t>(k)] = system.d * (k < lag ? rest : u[static_cast<std::size_t>(k - lag)]);
      }
      break;
    }
    case 1:
      Propagate<1>(system, u, rest, y);
      break;
    case 2:
      Propagate<2>(system, u, rest, y);
      break;
    case 3:
      Propagate<3>(system, u, rest, y);
      break;
    case 4:
      Propagate<4>(system, u, rest, y);
      break;
    default:
      Propagate<Eigen::Dynamic>(system, u, rest, y);
      break;
  }
}

std::vector<double> SimulateResponse(const TransferFunction& g, std::span<const double> u, double ts_s, double delay_s,
                                     std::optional<double> rest_input) {
  return SimulateResponse(DiscretiseZoh(g, ts_s, delay_s), u, rest_input);
}

}  // namespace valvemap
