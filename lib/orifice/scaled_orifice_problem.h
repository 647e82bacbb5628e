// The least-squares problem of fitting eq 3.8, scaled so every optimiser sees O(1) numbers
// (the map-fit acceptance: the SI coefficients span 1e-11 to 1e4).
//
// Scaling: xi = x / x_s, pi = dP / p_s, Q~ = Q / q_s with x_s, p_s, q_s the largest |x|, dP, Q
// of the data. In these units eq 3.8 reads
//   Q~ = [(b1 + b2 e^{a3 xi}) pi + b4 + b5 e^{a6 xi}] xi sqrt(pi)
// with scaled parameters p = (b1, b2, a3, b4, b5, a6):
//   b1 = C1 p_s^1.5 x_s / q_s, b2 likewise, a3 = C3 x_s, b4 = C4 p_s^0.5 x_s / q_s, b5 likewise,
//   a6 = C6 x_s.
// Residual of point n, weight w_n:
//   relative (default): r_n = w_n (Q_model / Q_n - 1)  (maximum likelihood for a meter whose
//                                                       noise is a percentage of reading)
//   absolute (eq 3.9):  r_n = w_n (Q~_model - Q~_n)
// Both are r_n = s_n Q~_model - t_n; for fixed (a3, a6) they are linear in (b1, b2, b4, b5),
// which ProjectLinear solves exactly (variable projection).
#pragma once

#include <Eigen/Core>
#include <algorithm>
#include <array>
#include <cstddef>
#include <cstdint>
#include <optional>
#include <span>
#include <vector>

#include "base/parallel_chunks.h"

namespace ceres {
class LossFunction;
}

namespace valvemap {

enum class Weighting { kRelative, kAbsolute };

struct OrificeScales {
  double x_m = 1.0;
  double dp_Pa = 1.0;
  double q_m3_per_s = 1.0;

  // p_i = C_i * factor_i (see the file comment).
  std::array<double, 6> Factors() const;
  std::array<double, 6> ScaledFromSi(const std::array<double, 6>& c) const;
  std::array<double, 6> SiFromScaled(const std::array<double, 6>& p) const;
};

using Matrix6 = Eigen::Matrix<double, 6, 6>;
using Vector6 = Eigen::Matrix<double, 6, 1>;

// Sums over the data of one fused residual + Jacobian pass.
struct NormalEquations {
  double cost = 0.0;              // sum rho(r_n^2) (rho(s) = s without a robust loss)
  Matrix6 jtj = Matrix6::Zero();  // sum w'_n J_n^T J_n, w'_n = rho'(r_n^2) (IRLS)
  Vector6 jtr = Vector6::Zero();  // sum w'_n J_n^T r_n (the exact half gradient of the cost)
};

class ScaledOrificeProblem {
 public:
  // Points (SI) with their weights w_n (any positive scale; empty: every w_n = 1, without a
  // buffer the size of the data); `stride` > 1 keeps every
  // stride-th point (a deterministic subsample for the simplex). The spans are viewed, not
  // copied: they must outlive the problem.
  ScaledOrificeProblem(std::span<const double> x_m, std::span<const double> dp_Pa, std::span<const double> q_m3_per_s,
                       std::span<const double> weight, Weighting weighting, const OrificeScales& scales,
                       std::size_t stride = 1);

  // Every point, its spool reading rounded into one of `bins` equal bins of xi over the data's
  // range, each bin's sums at the mean xi of its points: a squared-loss pass then costs
  // O(bins) on any data. An approximation (e^{a xi} taken at the bin mean: relative error
  // below (a h)^2 / 8 for bin width h), for the simplex's start only.
  static ScaledOrificeProblem Binned(std::span<const double> x_m, std::span<const double> dp_Pa,
                                     std::span<const double> q_m3_per_s, std::span<const double> weight,
                                     Weighting weighting, const OrificeScales& scales, std::size_t bins);

  std::size_t size() const { return size_; }
  // Spool readings with their own sums (the distinct readings; past 65536 of them, runs of
  // equal consecutive readings): the cost of one squared-loss evaluation or projection. Where
  // that would leave more than 3/4 of the points (a spool that moves sample to sample), no
  // sums are kept and every pass visits the points: size().
  std::size_t spool_readings() const { return per_point_ ? size_ : spool_xi_.size(); }

  // Variable projection: for scaled exponents (a3, a6) the (b1, b2, b4, b5) minimising sum r^2
  // (4x4 normal equations, LDLT); returns the full parameter vector and writes the cost.
  // `held` (scaled, in the order b1, b2, b4, b5; may be null) keeps the linear coefficients that
  // have a value at it and solves only for the others (the normal equations of the free ones
  // with the held ones' terms moved to the right-hand side).
  std::array<double, 6> ProjectLinear(double a3, double a6, double* cost,
                                      const std::array<std::optional<double>, 4>* held = nullptr) const;

  // One pass: cost, J^T J and J^T r at scaled parameters p, with the analytic Jacobian row
  //   dr/dp = s_n xi sqrt(pi) [pi, pi e3, b2 xi pi e3, 1, e6, b5 xi e6],  e3 = e^{a3 xi}, ...
  // `loss` (may be null) is applied per point, IRLS-weighted as described above.
  NormalEquations Evaluate(const std::array<double, 6>& p, const ceres::LossFunction* loss) const;

  // The residuals r_n at p (for the robust scale estimate).
  std::vector<double> Residuals(const std::array<double, 6>& p) const;

  // Predicted flows Q_n at p, SI (m^3/s), for the metrics; `q` is resized to size().
  void Predict(const std::array<double, 6>& p, std::vector<double>* q) const;

  // Threads for the passes over the points (ProjectLinear, Evaluate, Predict; default
  // DefaultThreads(), base/parallel_chunks.h). The passes give the same numbers, bit for bit, on
  // any count: the chunks of points and the order their sums are added in depend on size() only.
  void set_threads(unsigned threads) { threads_ = std::max(1u, threads); }
  // Below this many points a pass is one chunk on the calling thread. A pass costs about 15 ns a
  // point, so at 50,000 points it takes 0.75 ms, some 15 times a thread's start and join; below
  // that threads would not pay.
  static constexpr std::size_t kMinChunkedPoints = 50000;

 private:
  // e^{a3 xi} and e^{a6 xi} once per distinct spool reading (a held position read by an ADC
  // repeats its value; a grid has one per position), gathered per point: exact, and it spares
  // most of the exponentials on rig data.
  void Exponentials(double a3, double a6, Eigen::ArrayXd* e3, Eigen::ArrayXd* e6) const;
  // visit(lane, n, xi, e3, e6) for every point n in order (lane = n mod 4, for LaneSums) with
  // its scaled spool reading xi and e3 = e^{a3 xi}, e6 = e^{a6 xi}: from the distinct
  // readings, or (per_point_) computed a block of points at a time, vectorised, with no
  // buffer the size of the data.
  template <typename Visit>
  void ForEachPoint(double a3, double a6, Visit&& visit) const;
  // Per point (per_point_), kBlock points at a time with their terms (PointTerms) and
  // exponentials as arrays, so a pass is a few vectorised array operations and one small
  // matrix product per block; the last block is padded with points of weight 0 (all terms 0).
  static constexpr Eigen::Index kBlock = 256;
  using BlockArray = Eigen::Array<double, kBlock, 1>;
  struct PointBlock {
    BlockArray xi, a, b, t, e3, e6;
  };
  // visit(begin, count, block) for the blocks [first_block, last_block) in order.
  template <typename Visit>
  void ForEachBlock(double a3, double a6, std::size_t first_block, std::size_t last_block, Visit&& visit) const;
  std::size_t Blocks() const { return (size_ + kBlock - 1) / kBlock; }
  // The passes over the points cut the blocks into Chunks() contiguous chunks, one partial sum
  // each, added in chunk order: 1 below kMinChunkedPoints points (the order of a single running
  // sum, as on one thread), else kChunks.
  //   kChunks: fixed, so the sums are the same on any thread count; 8 keeps 2 threads (and up
  //   to 8) evenly loaded.
  static constexpr std::size_t kChunks = 8;
  std::size_t Chunks() const { return size_ < kMinChunkedPoints ? 1 : kChunks; }
  // visit(partial, begin, count, block) over every block, each chunk into its own Partial
  // (default-constructed zero sums), on threads_ threads; the partials in chunk order.
  template <typename Partial, typename Visit>
  std::vector<Partial> ChunkedBlocks(double a3, double a6, Visit&& visit) const;
  // The scaled xi and pi of the block of points from `begin`, padded with zeros; returns the
  // number of points in it.
  Eigen::Index LoadBlock(std::size_t begin, BlockArray* xi, BlockArray* pi) const;

  // Point n's terms of the residual r_n = A a + B b - t: a = s u pi, b = s u (u = xi sqrt(pi)),
  // target t, factor s; computed from the viewed data when needed (storing them would cost
  // 32 bytes a point, more memory traffic than the square root it saves).
  struct Terms {
    double a, b, t, s;
  };
  Terms PointTerms(std::size_t n) const;
  double Weight(std::size_t i) const { return weight_.empty() ? 1.0 : weight_[i]; }  // data index i

  std::span<const double> x_m_, dp_Pa_, q_m3_per_s_, weight_;
  std::size_t stride_ = 1;
  std::size_t size_ = 0;
  ScaledOrificeProblem() = default;
  void AccumulateMoments();
  bool per_point_ = false;  // no sums per spool reading: spool_, spool_xi_, moments_ empty
  bool relative_ = true;
  unsigned threads_ = DefaultThreads();
  OrificeScales scales_;
  std::vector<std::uint32_t> spool_;  // per point, the index of its distinct spool reading
  std::vector<double> spool_xi_;      // xi of each distinct spool reading, in order of appearance
  // Per distinct spool reading, sums over its points of a a, a b, b b, a t, b t, t t: there the
  // residual is r = A a + B b - t with A = b1 + b2 e3, B = b4 + b5 e6 the same for every point,
  // so the normal equations of the squared loss follow from these six sums exactly: each
  // evaluation costs O(distinct spool readings), not O(points) (sufficient statistics).
  struct SpoolMoments {
    double aa = 0.0, ab = 0.0, bb = 0.0, at = 0.0, bt = 0.0, tt = 0.0;
  };
  std::vector<SpoolMoments> moments_;
};

}  // namespace valvemap
