#include "stage/transfer_function.h"

#include <Eigen/Eigenvalues>
#include <algorithm>

#include "base/error.h"

namespace valvemap {
namespace {

double EvaluateAtZero(const std::vector<double>& p) { return p.empty() ? 0.0 : p.back(); }

}  // namespace

std::vector<double> MultiplyPolynomials(const std::vector<double>& p, const std::vector<double>& q) {
  VALVEMAP_CHECK(!p.empty() && !q.empty());
  std::vector<double> product(p.size() + q.size() - 1, 0.0);
  for (std::size_t i = 0; i < p.size(); ++i) {
    for (std::size_t j = 0; j < q.size(); ++j) product[i + j] += p[i] * q[j];
  }
  return product;
}

std::vector<std::complex<double>> PolynomialRoots(const std::vector<double>& coefficients) {
  auto first = std::find_if(coefficients.begin(), coefficients.end(), [](double c) { return c != 0.0; });
  const std::vector<double> p(first, coefficients.end());
  std::vector<std::complex<double>> roots;
  if (p.size() < 2) return roots;
  const Eigen::Index n = static_cast<Eigen::Index>(p.size()) - 1;
  Eigen::MatrixXd companion = Eigen::MatrixXd::Zero(n, n);
  for (Eigen::Index j = 0; j < n; ++j) companion(0, j) = -p[static_cast<std::size_t>(j) + 1] / p[0];
  for (Eigen::Index i = 1; i < n; ++i) companion(i, i - 1) = 1.0;
  const Eigen::EigenSolver<Eigen::MatrixXd> solver(companion, /*computeEigenvectors=*/false);
  for (Eigen::Index i = 0; i < n; ++i) roots.push_back(solver.eigenvalues()(i));
  std::sort(roots.begin(), roots.end(), [](const auto& a, const auto& b) {
    return a.real() != b.real() ? a.real() > b.real() : a.imag() > b.imag();
  });
  return roots;
}

double TransferFunction::DcGain() const { return EvaluateAtZero(numerator) / EvaluateAtZero(denominator); }

std::vector<std::complex<double>> TransferFunction::Poles() const { return PolynomialRoots(denominator); }
std::vector<std::complex<double>> TransferFunction::Zeros() const { return PolynomialRoots(numerator); }

bool TransferFunction::IsStable() const {
  const auto poles = Poles();
  return std::all_of(poles.begin(), poles.end(), [](const auto& p) { return p.real() < 0.0; });
}

TransferFunction Multiply(const TransferFunction& g1, const TransferFunction& g2) {
  return {MultiplyPolynomials(g1.numerator, g2.numerator), MultiplyPolynomials(g1.denominator, g2.denominator)};
}

std::complex<double> DominantPole(const TransferFunction& g) {
  const auto poles = g.Poles();
  VALVEMAP_CHECK(!poles.empty());
  return poles.front();
}

}  // namespace valvemap
