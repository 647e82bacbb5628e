#include "orifice/scaled_orifice_problem.h"

#include <ceres/loss_function.h>

#include <Eigen/Cholesky>
#include <Eigen/Dense>
#include <algorithm>
#include <cmath>
#include <unordered_map>

#include "base/error.h"

namespace valvemap {

std::array<double, 6> OrificeScales::Factors() const {
  const double slope = std::pow(dp_Pa, 1.5) * x_m / q_m3_per_s;  // C1, C2
  const double intercept = std::sqrt(dp_Pa) * x_m / q_m3_per_s;  // C4, C5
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

ScaledOrificeProblem::ScaledOrificeProblem(std::span<const double> x_m, std::span<const double> dp_Pa,
                                           std::span<const double> q_m3_per_s, std::span<const double> weight,
                                           Weighting weighting, const OrificeScales& scales, std::size_t stride)
    : x_m_(x_m),
      dp_Pa_(dp_Pa),
      q_m3_per_s_(q_m3_per_s),
      weight_(weight),
      stride_(stride),
      relative_(weighting == Weighting::kRelative),
      scales_(scales) {
  VALVEMAP_CHECK(stride >= 1 && dp_Pa.size() == x_m.size() && q_m3_per_s.size() == x_m.size() &&
                 (weight.empty() || weight.size() == x_m.size()));
  VALVEMAP_CHECK(x_m.size() < (std::size_t{1} << 32));
  const std::size_t n = (x_m.size() + stride - 1) / stride;
  size_ = n;
  spool_.resize(n);
  // Distinct readings by value; consecutive equal readings (the common case) skip the lookup.
  // Past kMaxLookedUpReadings distinct values (x that wanders sample to sample) only
  // consecutive equal readings are merged: a reading may then have several entries, whose sums
  // add up to the same normal equations, so this bounds the table without changing the result.
  constexpr std::size_t kMaxLookedUpReadings = 65536;
  std::unordered_map<double, std::uint32_t> index_of;
  auto xi_of = [&](std::size_t k) { return x_m[k * stride] / scales.x_m; };
  std::size_t k = 0;
  for (; k < n && index_of.size() < kMaxLookedUpReadings; ++k) {
    const double xi = xi_of(k);
    if (k > 0 && xi == spool_xi_[spool_[k - 1]]) {
      spool_[k] = spool_[k - 1];
      continue;
    }
    const auto [it, inserted] = index_of.try_emplace(xi, static_cast<std::uint32_t>(spool_xi_.size()));
    spool_[k] = it->second;
    if (inserted) spool_xi_.push_back(xi);
  }
  // Past the table every change of reading is an entry of its own: counted before they are
  // stored, so a spool that moves sample to sample costs one comparison a point here.
  std::size_t entries = spool_xi_.size();
  for (std::size_t m = std::max<std::size_t>(k, 1); m < n; ++m) entries += xi_of(m) != xi_of(m - 1);
  // Sums per reading cost 56 bytes a reading and as much per reading in a pass as a point
  // costs: past 3/4 of the points they save nothing.
  if (4 * entries > 3 * n) {
    per_point_ = true;
    // Released, not just emptied (12 bytes a point of the peak memory on a moving spool).
    std::vector<std::uint32_t>().swap(spool_);
    std::vector<double>().swap(spool_xi_);
    return;
  }
  for (; k < n; ++k) {
    const double xi = xi_of(k);
    if (xi == spool_xi_[spool_[k - 1]]) {
      spool_[k] = spool_[k - 1];
      continue;
    }
    spool_[k] = static_cast<std::uint32_t>(spool_xi_.size());
    spool_xi_.push_back(xi);
  }
  AccumulateMoments();
}

ScaledOrificeProblem ScaledOrificeProblem::Binned(std::span<const double> x_m, std::span<const double> dp_Pa,
                                                  std::span<const double> q_m3_per_s, std::span<const double> weight,
                                                  Weighting weighting, const OrificeScales& scales, std::size_t bins) {
  VALVEMAP_CHECK(bins >= 1 && !x_m.empty() && dp_Pa.size() == x_m.size() && q_m3_per_s.size() == x_m.size() &&
                 (weight.empty() || weight.size() == x_m.size()));
  ScaledOrificeProblem problem;
  problem.x_m_ = x_m;
  problem.dp_Pa_ = dp_Pa;
  problem.q_m3_per_s_ = q_m3_per_s;
  problem.weight_ = weight;
  problem.relative_ = weighting == Weighting::kRelative;
  problem.scales_ = scales;
  problem.size_ = x_m.size();
  const auto [low, high] = std::minmax_element(x_m.begin(), x_m.end());
  const double xi_low = *low / scales.x_m, width = (*high - *low) / scales.x_m / static_cast<double>(bins);
  std::vector<double> xi_sum(bins, 0.0);
  std::vector<std::size_t> count(bins, 0);
  problem.spool_.resize(x_m.size());
  for (std::size_t k = 0; k < x_m.size(); ++k) {
    const double xi = x_m[k] / scales.x_m;
    const double position = width > 0.0 ? (xi - xi_low) / width : 0.0;
    const auto bin = std::min(bins - 1, static_cast<std::size_t>(position));
    problem.spool_[k] = static_cast<std::uint32_t>(bin);
    xi_sum[bin] += xi;
    ++count[bin];
  }
  problem.spool_xi_.resize(bins);
  for (std::size_t b = 0; b < bins; ++b) {
    // An empty bin has zero sums: its xi only has to be finite.
    problem.spool_xi_[b] =
        count[b] > 0 ? xi_sum[b] / static_cast<double>(count[b]) : xi_low + width * static_cast<double>(b);
  }
  problem.AccumulateMoments();
  return problem;
}

void ScaledOrificeProblem::AccumulateMoments() {
  moments_.assign(spool_xi_.size(), SpoolMoments{});
  for (std::size_t k = 0; k < size_; ++k) {
    const Terms p = PointTerms(k);
    SpoolMoments& m = moments_[spool_[k]];
    m.aa += p.a * p.a;
    m.ab += p.a * p.b;
    m.bb += p.b * p.b;
    m.at += p.a * p.t;
    m.bt += p.b * p.t;
    m.tt += p.t * p.t;
  }
}

// Inlined: called once per point in every pass, where a call costs as much as its body.
inline ScaledOrificeProblem::Terms ScaledOrificeProblem::PointTerms(std::size_t n) const {
  const std::size_t i = n * stride_;
  const double xi = x_m_[i] / scales_.x_m;
  const double pi = dp_Pa_[i] / scales_.dp_Pa;
  const double q = q_m3_per_s_[i] / scales_.q_m3_per_s;
  const double w = Weight(i);
  const double s = relative_ ? w / q : w;
  const double u = s * xi * std::sqrt(pi);
  return {u * pi, u, relative_ ? w : w * q, s};
}

void ScaledOrificeProblem::Exponentials(double a3, double a6, Eigen::ArrayXd* e3, Eigen::ArrayXd* e6) const {
  const Eigen::Map<const Eigen::ArrayXd> xi(spool_xi_.data(), static_cast<Eigen::Index>(spool_xi_.size()));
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

  void Finish(Eigen::Matrix<double, K, K>* jtj, Eigen::Matrix<double, K, 1>* jtr, double* total_cost) const {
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
void ScaledOrificeProblem::ForEachPoint(double a3, double a6, Visit&& visit) const {
  const std::size_t n = size();
  if (!per_point_) {
    Eigen::ArrayXd e3, e6;
    Exponentials(a3, a6, &e3, &e6);
    for (std::size_t i = 0; i < n; ++i) {
      const std::uint32_t k = spool_[i];
      visit(static_cast<int>(i % kLanes), i, spool_xi_[k], e3[k], e6[k]);
    }
    return;
  }
  ForEachBlock(a3, a6, 0, Blocks(), [&](std::size_t begin, Eigen::Index count, const PointBlock& k) {
    for (Eigen::Index j = 0; j < count; ++j) {
      const std::size_t i = begin + static_cast<std::size_t>(j);
      visit(static_cast<int>(i % kLanes), i, k.xi[j], k.e3[j], k.e6[j]);
    }
  });
}

Eigen::Index ScaledOrificeProblem::LoadBlock(std::size_t begin, BlockArray* xi, BlockArray* pi) const {
  const auto count = static_cast<Eigen::Index>(std::min<std::size_t>(kBlock, size() - begin));
  for (Eigen::Index j = 0; j < count; ++j) {
    const std::size_t i = (begin + static_cast<std::size_t>(j)) * stride_;
    (*xi)[j] = x_m_[i] / scales_.x_m;
    (*pi)[j] = dp_Pa_[i] / scales_.dp_Pa;
  }
  xi->tail(kBlock - count).setZero();
  pi->tail(kBlock - count).setZero();
  return count;
}

template <typename Visit>
void ScaledOrificeProblem::ForEachBlock(double a3, double a6, std::size_t first_block, std::size_t last_block,
                                        Visit&& visit) const {
  PointBlock block;
  BlockArray pi, q, w;
  for (std::size_t begin = first_block * kBlock; begin < last_block * kBlock; begin += kBlock) {
    const Eigen::Index count = LoadBlock(begin, &block.xi, &pi);
    for (Eigen::Index j = 0; j < count; ++j) {
      q[j] = q_m3_per_s_[(begin + static_cast<std::size_t>(j)) * stride_] / scales_.q_m3_per_s;
    }
    if (weight_.empty()) {
      w.head(count).setOnes();
    } else {
      for (Eigen::Index j = 0; j < count; ++j) w[j] = weight_[(begin + static_cast<std::size_t>(j)) * stride_];
    }
    q.tail(kBlock - count).setOnes();
    w.tail(kBlock - count).setZero();
    // As PointTerms.
    const BlockArray s = relative_ ? BlockArray(w / q) : w;
    block.b = s * block.xi * pi.sqrt();
    block.a = block.b * pi;
    block.t = relative_ ? w : BlockArray(w * q);
    block.e3 = (a3 * block.xi).exp();
    block.e6 = (a6 * block.xi).exp();
    visit(begin, count, block);
  }
}

template <typename Partial, typename Visit>
std::vector<Partial> ScaledOrificeProblem::ChunkedBlocks(double a3, double a6, Visit&& visit) const {
  std::vector<Partial> partial(Chunks());
  RunChunks(partial.size(), threads_, [&](std::size_t c) {
    const ChunkRange blocks = ChunkOf(Blocks(), partial.size(), c);
    ForEachBlock(a3, a6, blocks.begin, blocks.end, [&](std::size_t begin, Eigen::Index count, const PointBlock& k) {
      visit(partial[c], begin, count, k);
    });
  });
  return partial;
}

std::array<double, 6> ScaledOrificeProblem::ProjectLinear(double a3, double a6, double* cost,
                                                          const std::array<std::optional<double>, 4>* held) const {
  Eigen::Matrix4d hth;
  Eigen::Vector4d htt;
  double tt = 0.0;
  if (per_point_) {
    // h_n = (a, a e3, b, b e6) of each point, t_n its target.
    struct Sums {
      Eigen::Matrix4d hth = Eigen::Matrix4d::Zero();
      Eigen::Vector4d htt = Eigen::Vector4d::Zero();
      double tt = 0.0;
    };
    const std::vector<Sums> chunks =
        ChunkedBlocks<Sums>(a3, a6, [](Sums& sums, std::size_t, Eigen::Index, const PointBlock& k) {
          Eigen::Matrix<double, kBlock, 4> h;
          h.col(0) = k.a.matrix();
          h.col(1) = (k.a * k.e3).matrix();
          h.col(2) = k.b.matrix();
          h.col(3) = (k.b * k.e6).matrix();
          sums.hth.noalias() += h.transpose() * h;
          sums.htt.noalias() += h.transpose() * k.t.matrix();
          sums.tt += k.t.square().sum();
        });
    hth.setZero();
    htt.setZero();
    for (const Sums& chunk : chunks) {
      hth += chunk.hth;
      htt += chunk.htt;
      tt += chunk.tt;
    }
  } else {
    Eigen::ArrayXd e3, e6;
    Exponentials(a3, a6, &e3, &e6);
    // h = a u + b v per point with u = (1, e3) on (b1, b2) and v = (1, e6) on (b4, b5) per
    // spool reading: H^T H is assembled from its three 2x2 blocks.
    Eigen::Matrix2d uu = Eigen::Matrix2d::Zero(), uv = Eigen::Matrix2d::Zero(), vv = Eigen::Matrix2d::Zero();
    Eigen::Vector2d ut = Eigen::Vector2d::Zero(), vt = Eigen::Vector2d::Zero();
    for (std::size_t k = 0; k < moments_.size(); ++k) {
      const SpoolMoments& m = moments_[k];
      const Eigen::Vector2d u(1.0, e3[k]), v(1.0, e6[k]);
      uu.noalias() += m.aa * u * u.transpose();
      uv.noalias() += m.ab * u * v.transpose();
      vv.noalias() += m.bb * v * v.transpose();
      ut += m.at * u;
      vt += m.bt * v;
      tt += m.tt;
    }
    hth << uu, uv, uv.transpose(), vv;
    htt << ut, vt;
  }
  Eigen::Vector4d beta;
  if (held == nullptr) {
    beta = hth.ldlt().solve(htt);
  } else {
    // Minimise over the free subset f with the held subset h fixed: H_ff b_f = t_f - H_fh b_h.
    std::vector<int> free;
    for (int i = 0; i < 4; ++i) {
      beta[i] = (*held)[i].value_or(0.0);
      if (!(*held)[i]) free.push_back(i);
    }
    const Eigen::Vector4d rhs = htt - hth * beta;  // beta holds only the held values here
    const auto f = static_cast<Eigen::Index>(free.size());
    Eigen::MatrixXd h_ff(f, f);
    Eigen::VectorXd r_f(f);
    for (Eigen::Index i = 0; i < f; ++i) {
      r_f[i] = rhs[free[i]];
      for (Eigen::Index k = 0; k < f; ++k) h_ff(i, k) = hth(free[i], free[k]);
    }
    const Eigen::VectorXd b_f = h_ff.ldlt().solve(r_f);
    for (Eigen::Index i = 0; i < f; ++i) beta[free[i]] = b_f[i];
  }
  *cost = tt - 2.0 * beta.dot(htt) + beta.dot(hth * beta);
  return {beta[0], beta[1], a3, beta[2], beta[3], a6};
}

NormalEquations ScaledOrificeProblem::Evaluate(const std::array<double, 6>& p, const ceres::LossFunction* loss) const {
  LaneSums<6> sums;
  auto point = [&](int lane, std::size_t n, double xi, double e3, double e6) {
    const Terms terms = PointTerms(n);
    const double a = terms.a, b = terms.b;
    // Jacobian row dr/dp (see the header); r = s Q~_model - t, eq 3.8 scaled.
    const double j[6] = {a, a * e3, p[1] * xi * a * e3, b, b * e6, p[4] * xi * b * e6};
    const double r = p[0] * j[0] + p[1] * j[1] + p[3] * j[3] + p[4] * j[4] - terms.t;
    double rho[3] = {r * r, 1.0, 0.0};  // squared loss
    if (loss != nullptr) loss->Evaluate(r * r, rho);
    sums.Add(lane, j, r, rho[1], rho[0]);
  };
  NormalEquations result;
  if (per_point_) {
    // The same rows a block at a time: J^T W J and J^T W r as matrix products.
    const std::vector<NormalEquations> chunks = ChunkedBlocks<NormalEquations>(
        p[2], p[5], [&](NormalEquations& chunk_sums, std::size_t, Eigen::Index count, const PointBlock& k) {
          Eigen::Matrix<double, kBlock, 6> j;
          j.col(0) = k.a.matrix();
          j.col(1) = (k.a * k.e3).matrix();
          j.col(2) = (p[1] * k.xi * k.a * k.e3).matrix();
          j.col(3) = k.b.matrix();
          j.col(4) = (k.b * k.e6).matrix();
          j.col(5) = (p[4] * k.xi * k.b * k.e6).matrix();
          const BlockArray r = p[0] * k.a + p[1] * k.a * k.e3 + p[3] * k.b + p[4] * k.b * k.e6 - k.t;
          if (loss == nullptr) {
            chunk_sums.cost += r.square().sum();  // padding: r = 0
            chunk_sums.jtj.noalias() += j.transpose() * j;
            chunk_sums.jtr.noalias() += j.transpose() * r.matrix();
            return;
          }
          BlockArray w = BlockArray::Zero();
          for (Eigen::Index i = 0; i < count; ++i) {
            double rho[3];
            loss->Evaluate(r[i] * r[i], rho);
            chunk_sums.cost += rho[0];
            w[i] = rho[1];
          }
          chunk_sums.jtj.noalias() += j.transpose() * w.matrix().asDiagonal() * j;
          chunk_sums.jtr.noalias() += j.transpose() * (w * r).matrix();
        });
    for (const NormalEquations& chunk : chunks) {
      result.cost += chunk.cost;
      result.jtj += chunk.jtj;
      result.jtr += chunk.jtr;
    }
    return result;
  }
  if (loss != nullptr) {
    ForEachPoint(p[2], p[5], point);
    sums.Finish(&result.jtj, &result.jtr, &result.cost);
    return result;
  }
  Eigen::ArrayXd e3, e6;
  Exponentials(p[2], p[5], &e3, &e6);
  // Squared loss: per spool reading, J_n = a_n u + b_n v and r_n = A a_n + B b_n - t_n (see
  // SpoolMoments), u = (1, e3, b2 xi e3) on (b1, b2, a3) and v = (1, e6, b5 xi e6) on
  // (b4, b5, a6): J^T J from its three 3x3 blocks.
  Eigen::Matrix3d uu = Eigen::Matrix3d::Zero(), uv = Eigen::Matrix3d::Zero(), vv = Eigen::Matrix3d::Zero();
  Eigen::Vector3d ur = Eigen::Vector3d::Zero(), vr = Eigen::Vector3d::Zero();
  for (std::size_t k = 0; k < moments_.size(); ++k) {
    const SpoolMoments& m = moments_[k];
    const double xi = spool_xi_[k];
    const Eigen::Vector3d u(1.0, e3[k], p[1] * xi * e3[k]);
    const Eigen::Vector3d v(1.0, e6[k], p[4] * xi * e6[k]);
    const double big_a = p[0] + p[1] * e3[k], big_b = p[3] + p[4] * e6[k];
    uu.noalias() += m.aa * u * u.transpose();
    uv.noalias() += m.ab * u * v.transpose();
    vv.noalias() += m.bb * v * v.transpose();
    ur += (big_a * m.aa + big_b * m.ab - m.at) * u;
    vr += (big_a * m.ab + big_b * m.bb - m.bt) * v;
    result.cost += big_a * big_a * m.aa + 2.0 * big_a * big_b * m.ab + big_b * big_b * m.bb - 2.0 * big_a * m.at -
                   2.0 * big_b * m.bt + m.tt;
  }
  result.jtj << uu, uv, uv.transpose(), vv;
  result.jtr << ur, vr;
  return result;
}

std::vector<double> ScaledOrificeProblem::Residuals(const std::array<double, 6>& p) const {
  std::vector<double> r(size());
  ForEachPoint(p[2], p[5], [&](int, std::size_t n, double, double e3, double e6) {
    const Terms terms = PointTerms(n);
    r[n] = (p[0] + p[1] * e3) * terms.a + (p[3] + p[4] * e6) * terms.b - terms.t;  // as Evaluate
  });
  return r;
}

void ScaledOrificeProblem::Predict(const std::array<double, 6>& p, std::vector<double>* q) const {
  q->resize(size());
  if (per_point_) {
    // The expression below a block at a time, vectorised: element by element the same operations
    // in the same order, so the same predictions, without the residual terms of ForEachBlock.
    // Each point's prediction is its own, so the chunks only share the work.
    RunChunks(Chunks(), threads_, [&](std::size_t c) {
      const ChunkRange blocks = ChunkOf(Blocks(), Chunks(), c);
      BlockArray xi, pi, predicted;
      for (std::size_t begin = blocks.begin * kBlock; begin < blocks.end * kBlock; begin += kBlock) {
        const Eigen::Index count = LoadBlock(begin, &xi, &pi);
        const BlockArray e3 = (p[2] * xi).exp(), e6 = (p[5] * xi).exp();
        predicted = scales_.q_m3_per_s * (((p[0] + p[1] * e3) * pi + p[3] + p[4] * e6) * xi * pi.sqrt());
        std::copy(predicted.data(), predicted.data() + count, q->begin() + static_cast<std::ptrdiff_t>(begin));
      }
    });
    return;
  }
  ForEachPoint(p[2], p[5], [&](int, std::size_t n, double xi, double e3, double e6) {
    const double pi = dp_Pa_[n * stride_] / scales_.dp_Pa;
    // eq 3.8 in the scaled units of the file comment.
    const double q_scaled = ((p[0] + p[1] * e3) * pi + p[3] + p[4] * e6) * xi * std::sqrt(pi);
    (*q)[n] = scales_.q_m3_per_s * q_scaled;
  });
}

}  // namespace valvemap
