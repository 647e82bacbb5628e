#include "stage/arx_model.h"

#include <Eigen/Dense>
#include <algorithm>
#include <cmath>
#include <cstdio>

#include "stage/transfer_function.h"

namespace valvemap {
namespace {

int FirstPredicted(const ArxOrders& orders) { return std::max(orders.na, orders.nk + orders.nb - 1); }

}  // namespace

Expected<ArxOrders> ArxOrdersFromString(const std::string& text) {
  ArxOrders orders;
  char tail = 0;
  if (std::sscanf(text.c_str(), "arx:%d,%d,%d%c", &orders.na, &orders.nb, &orders.nk, &tail) != 3 || orders.na < 0 ||
      orders.nb < 1 || orders.nk < 0 || orders.na > 20 || orders.nb > 20 || orders.nk > 100) {
    return UsageError("bad ARX orders \"" + text +
                      "\" (expected arx:na,nb,nk with 0 <= na <= 20, "
                      "1 <= nb <= 20, 0 <= nk <= 100, e.g. arx:3,2,1)");
  }
  return orders;
}

std::vector<double> ArxModel::Simulate(std::span<const double> u, std::span<const double> y_initial) const {
  const std::size_t start = std::min<std::size_t>(static_cast<std::size_t>(FirstPredicted(orders)), u.size());
  std::vector<double> y(u.size(), 0.0);
  for (std::size_t t = 0; t < start; ++t) y[t] = y_initial[t];
  for (std::size_t t = start; t < u.size(); ++t) {
    double value = constant;
    for (int i = 1; i <= orders.na; ++i)
      value -= a[static_cast<std::size_t>(i - 1)] * y[t - static_cast<std::size_t>(i)];
    for (int j = 0; j < orders.nb; ++j) {
      value += b[static_cast<std::size_t>(j)] * u[t - static_cast<std::size_t>(orders.nk + j)];
    }
    y[t] = value;
  }
  return y;
}

std::vector<std::complex<double>> ArxModel::Poles() const {
  std::vector<double> polynomial{1.0};
  polynomial.insert(polynomial.end(), a.begin(), a.end());
  return PolynomialRoots(polynomial);
}

Expected<ArxModel> FitArx(std::span<const double> u, std::span<const double> y, const ArxOrders& orders,
                          bool with_constant) {
  const int start = FirstPredicted(orders);
  const int unknowns = orders.na + orders.nb + (with_constant ? 1 : 0);
  const long rows = static_cast<long>(y.size()) - start;
  if (rows <= unknowns) {
    return BadInput("record too short for ARX [" + std::to_string(orders.na) + " " + std::to_string(orders.nb) + " " +
                    std::to_string(orders.nk) + "]: " + std::to_string(y.size()) + " samples");
  }
  const auto [low, high] = std::minmax_element(u.begin(), u.end());
  if (!(*high > *low)) return BadInput("the input is flat (no excitation), nothing to identify");
  Eigen::MatrixXd design(rows, unknowns);
  Eigen::VectorXd target(rows);
  for (long r = 0; r < rows; ++r) {
    const std::size_t t = static_cast<std::size_t>(r + start);
    int column = 0;
    for (int i = 1; i <= orders.na; ++i) design(r, column++) = -y[t - static_cast<std::size_t>(i)];
    for (int j = 0; j < orders.nb; ++j) design(r, column++) = u[t - static_cast<std::size_t>(orders.nk + j)];
    if (with_constant) design(r, column++) = 1.0;
    target(r) = y[t];
  }
  const Eigen::ColPivHouseholderQR<Eigen::MatrixXd> qr(design);
  if (qr.rank() < unknowns) return BadInput("ARX regressors are linearly dependent (input not exciting enough)");
  const Eigen::VectorXd theta = qr.solve(target);
  const Eigen::VectorXd residual = design * theta - target;
  ArxModel model;
  model.orders = orders;
  model.a.assign(theta.data(), theta.data() + orders.na);
  model.b.assign(theta.data() + orders.na, theta.data() + orders.na + orders.nb);
  model.constant = with_constant ? theta(unknowns - 1) : 0.0;
  model.one_step_rms = std::sqrt(residual.squaredNorm() / static_cast<double>(rows));
  const double variance = residual.squaredNorm() / static_cast<double>(rows - unknowns);
  const Eigen::MatrixXd covariance = (design.transpose() * design).inverse() * variance;
  for (int i = 0; i < unknowns; ++i) model.standard_errors.push_back(std::sqrt(covariance(i, i)));
  return model;
}

}  // namespace valvemap
