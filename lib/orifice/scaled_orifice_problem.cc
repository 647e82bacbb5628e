#include "orifice/scaled_orifice_problem.h"

#include <ceres/loss_function.h>

#include <Eigen/Cholesky>
#include <Eigen/Dense>
#include <algorithm>
#include <cmath>

#include "base/error.h"

namespace valvemap {

std::array<double, 6> OrificeScales::Factors() const {
  const double slope = std::pow(dp_Pa, 1.5) * x_m / q_m3_per_s;   // C1, C2
  const double intercept = std::sqrt(dp_Pa) * x_m / q_m3_per_s;   // C4, C5
  return {slope, slope, x_m, intercept, intercept, x_m};
}

std::array<double, 6> OrificeScales::ScaledFromSi(const std::array<double, 6>& c) const {
  const auto f = Factors();
  std::array<double, 6> p{};
  for (std::size_t i = 0; i < 6; ++i) p[i] = c[i] * f[i];
  return p;
}

std::array<double, 6> OrificeScales::SiFromScaled(const std::array<double, 6>& p) const {
  const auto f = Factors();
  std::array<double, 6> c{};
  for (std::size_t i = 0; i < 6; ++i) c[i] = p[i] / f[i];
  return c;
}

ScaledOrificeProblem::ScaledOrificeProblem(std::span<const double> x_m,
                                           std::span<const double> dp_Pa,
                                           std::span<const double> q_m3_per_s,
                                           std::span<const double> weight, Weighting weighting,
                                           const OrificeScales& scales, std::size_t stride)
    : q_scale_m3_per_s_(scales.q_m3_per_s) {
  VALVEMAP_CHECK(stride >= 1 && dp_Pa.size() == x_m.size() && q_m3_per_s.size() == x_m.size() &&
                 weight.size() == x_m.size());
  VALVEMAP_CHECK(x_m.size() < (std::size_t{1} << 32));
  const std::size_t n = (x_m.size() + stride - 1) / stride;
  a_.resize(n);
  b_.resize(n);
  t_.resize(n);
  s_.resize(n);
  run_.resize(n);
  const bool relative = weighting == Weighting::kRelative;
  for (std::size_t k = 0, i = 0; k < n; ++k, i += stride) {
    const double xi = x_m[i] / scales.x_m;
    const double pi = dp_Pa[i] / scales.dp_Pa;
    const double q = q_m3_per_s[i] / scales.q_m3_per_s;
    const double s = relative ? weight[i] / q : weight[i];
    const double u = s * xi * std::sqrt(pi);
    if (run_xi_.empty() || xi != run_xi_.back()) run_xi_.push_back(xi);
    run_[k] = static_cast<std::uint32_t>(run_xi_.size() - 1);
    a_[k] = u * pi;
    b_[k] = u;
    t_[k] = relative ? weight[i] : weight[i] * q;
    s_[k] = s;
  }
  moments_.assign(run_xi_.size(), RunMoments{});
  for (std::size_t k = 0; k < n; ++k) {
    RunMoments& m = moments_[run_[k]];
    m.aa += a_[k] * a_[k];
    m.ab += a_[k] * b_[k];
    m.bb += b_[k] * b_[k];
    m.at += a_[k] * t_[k];
    m.bt += b_[k] * t_[k];
    m.tt += t_[k] * t_[k];
  }
}

void ScaledOrificeProblem::Exponentials(double a3, double a6, Eigen::ArrayXd* e3,
                                        Eigen::ArrayXd* e6) const {
  const Eigen::Map<const Eigen::ArrayXd> xi(run_xi_.data(), static_cast<Eigen::Index>(run_xi_.size()));
  *e3 = (a3 * xi).exp();
  *e6 = (a6 * xi).exp();
}

namespace {

// sum w j j^T (lower triangle, 21 terms) and sum w r j (6), accumulated in kLanes independent
// lanes over consecutive points so the compiler can keep them in vector registers (a single
// running sum would serialise every addition).
constexpr int kLanes = 4;

template <int K>
struct LaneSums {
  static constexpr int kTerms = K * (K + 1) / 2 + K;
  double acc[kTerms][kLanes] = {};
  double cost[kLanes] = {};

  void Add(int lane, const double (&j)[K], double r, double w, double cost_term) {
    int index = 0;
    for (int row = 0; row < K; ++row) {
      const double wj = w * j[row];
      for (int col = 0; col <= row; ++col) acc[index++][lane] += wj * j[col];
      acc[K * (K + 1) / 2 + row][lane] += wj * r;
    }
    cost[lane] += cost_term;
  }

  void Finish(Eigen::Matrix<double, K, K>* jtj, Eigen::Matrix<double, K, 1>* jtr,
              double* total_cost) const {
    auto lanes = [&](int term) {
      double sum = 0.0;
      for (int l = 0; l < kLanes; ++l) sum += acc[term][l];
      return sum;
    };
    int index = 0;
    for (int row = 0; row < K; ++row) {
      for (int col = 0; col <= row; ++col) (*jtj)(row, col) = (*jtj)(col, row) = lanes(index++);
      (*jtr)[row] = lanes(K * (K + 1) / 2 + row);
    }
    *total_cost = 0.0;
    for (int l = 0; l < kLanes; ++l) *total_cost += cost[l];
  }
};

}  // namespace

template <typename Visit>
void ScaledOrificeProblem::ForEachPoint(Visit&& visit) const {
  const std::size_t n = a_.size();
  std::size_t i = 0;
  for (; i + kLanes <= n; i += kLanes) {
    for (int lane = 0; lane < kLanes; ++lane) visit(lane, i + static_cast<std::size_t>(lane));
  }
  for (int lane = 0; i < n; ++i, ++lane) visit(lane, i);
}

std::array<double, 6> ScaledOrificeProblem::ProjectLinear(double a3, double a6,
                                                          double* cost) const {
  Eigen::ArrayXd e3, e6;
  Exponentials(a3, a6, &e3, &e6);
  // h = a u + b v per point, u = (1, e3, 0, 0), v = (0, 0, 1, e6) per run.
  Eigen::Matrix4d hth = Eigen::Matrix4d::Zero();
  Eigen::Vector4d htt = Eigen::Vector4d::Zero();
  double tt = 0.0;
  for (std::size_t k = 0; k < moments_.size(); ++k) {
    const RunMoments& m = moments_[k];
    const Eigen::Vector4d u(1.0, e3[k], 0.0, 0.0), v(0.0, 0.0, 1.0, e6[k]);
    hth.noalias() += m.aa * u * u.transpose() + m.ab * (u * v.transpose() + v * u.transpose()) +
                     m.bb * v * v.transpose();
    htt.noalias() += m.at * u + m.bt * v;
    tt += m.tt;
  }
  const Eigen::Vector4d beta = hth.ldlt().solve(htt);
  *cost = tt - 2.0 * beta.dot(htt) + beta.dot(hth * beta);
  return {beta[0], beta[1], a3, beta[2], beta[3], a6};
}

NormalEquations ScaledOrificeProblem::Evaluate(const std::array<double, 6>& p,
                                               const ceres::LossFunction* loss) const {
  Eigen::ArrayXd e3, e6;
  Exponentials(p[2], p[5], &e3, &e6);
  LaneSums<6> sums;
  auto point = [&](int lane, std::size_t n) {
    const std::uint32_t k = run_[n];
    const double a = a_[n], b = b_[n], xi = run_xi_[k];
    // Jacobian row dr/dp (see the header); r = s Q~_model - t, eq 3.8 scaled.
    const double j[6] = {a, a * e3[k], p[1] * xi * a * e3[k], b, b * e6[k], p[4] * xi * b * e6[k]};
    const double r = p[0] * j[0] + p[1] * j[1] + p[3] * j[3] + p[4] * j[4] - t_[n];
    double rho[3];
    loss->Evaluate(r * r, rho);
    sums.Add(lane, j, r, rho[1], rho[0]);
  };
  NormalEquations result;
  if (loss != nullptr) {
    ForEachPoint(point);
    sums.Finish(&result.jtj, &result.jtr, &result.cost);
    return result;
  }
  // Squared loss: per run, J_n = a_n u + b_n v and r_n = A a_n + B b_n - t_n (see RunMoments).
  for (std::size_t k = 0; k < moments_.size(); ++k) {
    const RunMoments& m = moments_[k];
    const double xi = run_xi_[k];
    const Vector6 u(1.0, e3[k], p[1] * xi * e3[k], 0.0, 0.0, 0.0);
    const Vector6 v(0.0, 0.0, 0.0, 1.0, e6[k], p[4] * xi * e6[k]);
    const double big_a = p[0] + p[1] * e3[k], big_b = p[3] + p[4] * e6[k];
    result.jtj.noalias() += m.aa * u * u.transpose() + m.ab * (u * v.transpose() + v * u.transpose()) +
                            m.bb * v * v.transpose();
    result.jtr.noalias() += (big_a * m.aa + big_b * m.ab - m.at) * u + (big_a * m.ab + big_b * m.bb - m.bt) * v;
    result.cost += big_a * big_a * m.aa + 2.0 * big_a * big_b * m.ab + big_b * big_b * m.bb -
                   2.0 * big_a * m.at - 2.0 * big_b * m.bt + m.tt;
  }
  return result;
}

std::vector<double> ScaledOrificeProblem::Residuals(const std::array<double, 6>& p) const {
  Eigen::ArrayXd e3, e6;
  Exponentials(p[2], p[5], &e3, &e6);
  std::vector<double> r(a_.size());
  for (std::size_t n = 0; n < a_.size(); ++n) {
    const std::uint32_t k = run_[n];
    r[n] = (p[0] + p[1] * e3[k]) * a_[n] + (p[3] + p[4] * e6[k]) * b_[n] - t_[n];  // as Evaluate
  }
  return r;
}

std::vector<double> ScaledOrificeProblem::Predict(const std::array<double, 6>& p) const {
  std::vector<double> q = Residuals(p);
  for (std::size_t n = 0; n < q.size(); ++n) q[n] = q_scale_m3_per_s_ * (q[n] + t_[n]) / s_[n];
  return q;
}

}  // namespace valvemap
