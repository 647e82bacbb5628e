#include "orifice/orifice_fit.h"

#include <ceres/ceres.h>
#include <ceres/manifold.h>

#include <Eigen/Eigenvalues>
#include <algorithm>
#include <cmath>
#include <memory>
#include <sstream>

#include "orifice/map_uncertainty.h"
#include "signal/parameter_covariance.h"

namespace valvemap {
namespace {

// Initial simplex: 10 % of each exponent (eq 3.11), at least 0.1 for an exponent near zero.
constexpr double kMinSimplexStep = 0.1;
// Huber and Cauchy parameters for 95 % efficiency under Gaussian noise (Holland and Welsch
// 1977), times the robust residual scale 1.4826 MAD.
constexpr double kHuberEfficiency95 = 1.345;
constexpr double kCauchyEfficiency95 = 2.385;
constexpr double kMadToSigma = 1.4826;
constexpr int kBandGrid = 9;  // 9 x 9 grid over the data domain
// Simplex results closer than this (scaled exponents) are one optimum, refined once.
constexpr double kSameExponent = 1e-6;
// An exponent (C3, C6) needs three spool positions to be determined: below that no reduced
// model is tried either, the data show nothing of the x dependence beyond the factor x.
constexpr std::size_t kMinSpoolPositions = 3;

// The data enter Ceres through one fused pass (ScaledOrificeProblem::Evaluate) that forms
// G = J^T W J, g = J^T W r and the cost C. Ceres is handed the equivalent 7-residual problem
//   J~ = Lambda^{1/2} V^T (6 rows; G = V Lambda V^T),  r~ = Lambda^{-1/2} V^T g,
//   r~_7 = sqrt(C - |r~|^2) (zero Jacobian row),
// which has J~^T J~ = G, J~^T r~ = g and |r~|^2 = C: the same Levenberg-Marquardt steps, step
// acceptance and covariance as the N-residual problem, at one data pass per evaluation.
class NormalEquationCost final : public ceres::SizedCostFunction<7, 6> {
 public:
  NormalEquationCost(const ScaledOrificeProblem& problem, const ceres::LossFunction* loss)
      : problem_(problem), loss_(loss) {}

  bool Evaluate(double const* const* parameters, double* residuals, double** jacobians) const override {
    std::array<double, 6> p;
    std::copy(parameters[0], parameters[0] + 6, p.begin());
    const NormalEquations& sums = Sums(p);
    if (!std::isfinite(sums.cost) || !sums.jtj.allFinite()) return false;
    const Eigen::SelfAdjointEigenSolver<Matrix6> eigen(sums.jtj);
    const Vector6 lambda = eigen.eigenvalues();
    const Matrix6& v = eigen.eigenvectors();
    const Vector6 vtg = v.transpose() * sums.jtr;
    const double floor = lambda.maxCoeff() * std::numeric_limits<double>::epsilon();
    double explained = 0.0;
    for (int i = 0; i < 6; ++i) {
      const bool kept = lambda[i] > floor;
      const double sqrt_lambda = kept ? std::sqrt(lambda[i]) : 0.0;
      residuals[i] = kept ? vtg[i] / sqrt_lambda : 0.0;
      explained += residuals[i] * residuals[i];
      if (jacobians != nullptr && jacobians[0] != nullptr) {
        for (int k = 0; k < 6; ++k) jacobians[0][i * 6 + k] = sqrt_lambda * v(k, i);
      }
    }
    residuals[6] = std::sqrt(std::max(0.0, sums.cost - explained));
    if (jacobians != nullptr && jacobians[0] != nullptr) {
      std::fill(jacobians[0] + 36, jacobians[0] + 42, 0.0);
    }
    return true;
  }

  // The sums at p, from one of the last two evaluations when p is the same point: Ceres
  // evaluates the accepted point again for its Jacobian, and after a last rejected or
  // converged trial step it evaluates the final point once more; the covariance and the
  // identifiability check need it again too. Each data pass saved is O(N) on a moving spool.
  const NormalEquations& Sums(const std::array<double, 6>& p) const {
    for (const Cached& entry : cache_) {
      if (entry.valid && entry.p == p) return entry.sums;
    }
    Cached& oldest = cache_[next_];
    next_ = 1 - next_;
    oldest = {true, p, problem_.Evaluate(p, loss_)};
    return oldest.sums;
  }

 private:
  struct Cached {
    bool valid = false;
    std::array<double, 6> p{};
    NormalEquations sums;
  };
  const ScaledOrificeProblem& problem_;
  const ceres::LossFunction* loss_;
  mutable std::array<Cached, 2> cache_;
  mutable std::size_t next_ = 0;  // the entry the next evaluation replaces
};

struct Refinement {
  std::array<double, 6> p{};
  double initial_cost = 0.0, cost = 0.0;  // sum of squares (scaled units), at the start and the end
  std::string termination;
  int iterations = 0;
  bool usable = false;
  NormalEquations at_optimum;
};

// Levenberg-Marquardt from `start` with the coefficients `held` (indices 0..5, at most five)
// kept at their start values.
Refinement RefineWithCeres(const ScaledOrificeProblem& problem, const ceres::LossFunction* loss,
                           const std::array<double, 6>& start, const std::vector<int>& held) {
  Refinement result;
  result.p = start;
  auto* cost = new NormalEquationCost(problem, loss);
  ceres::Problem ceres_problem;  // owns the cost function and the manifold
  ceres_problem.AddResidualBlock(cost, nullptr, result.p.data());
  if (!held.empty()) ceres_problem.SetManifold(result.p.data(), new ceres::SubsetManifold(6, held));
  ceres::Solver::Options options;
  options.minimizer_type = ceres::TRUST_REGION;
  options.trust_region_strategy_type = ceres::LEVENBERG_MARQUARDT;
  options.linear_solver_type = ceres::DENSE_QR;
  options.max_num_iterations = 200;
  options.function_tolerance = 1e-12;
  options.gradient_tolerance = 1e-14;
  options.parameter_tolerance = 1e-12;
  options.num_threads = 1;
  options.logging_type = ceres::SILENT;
  ceres::Solver::Summary summary;
  ceres::Solve(options, &ceres_problem, &summary);
  result.initial_cost = 2.0 * summary.initial_cost;  // Ceres' cost is half the sum of squares
  result.cost = 2.0 * summary.final_cost;
  result.termination = ceres::TerminationTypeToString(summary.termination_type);
  result.iterations = static_cast<int>(summary.iterations.size()) - 1;
  result.usable = summary.IsSolutionUsable() && summary.termination_type == ceres::CONVERGENCE;
  result.at_optimum = cost->Sums(result.p);
  return result;
}

bool SameExponents(const std::vector<double>& a, const std::vector<double>& b) {
  return std::abs(a[0] - b[0]) < kSameExponent && std::abs(a[1] - b[1]) < kSameExponent;
}

// The shared check (signal/identifiability.h) over the coefficients `free` (indices into C1..C6),
// on J^T J of the scaled Jacobian restricted to them.
Eigen::MatrixXd Restricted(const Matrix6& jtj, const std::vector<int>& free) {
  const auto n = static_cast<Eigen::Index>(free.size());
  Eigen::MatrixXd restricted(n, n);
  for (Eigen::Index i = 0; i < n; ++i) {
    for (Eigen::Index k = 0; k < n; ++k) restricted(i, k) = jtj(free[i], free[k]);
  }
  return restricted;
}

Identifiability CheckIdentifiability(const Matrix6& jtj, const std::vector<int>& free) {
  std::vector<std::string> names;
  for (int i : free) names.push_back(kCoefficientNames[i]);
  return valvemap::CheckIdentifiability(Restricted(jtj, free), names);
}

// The held coefficients in scaled units and the indices of the free ones.
struct Holding {
  std::array<std::optional<double>, 6> scaled;
  std::array<std::optional<double>, 4> linear;  // b1, b2, b4, b5 of `scaled`
  std::vector<int> free, held;                  // indices into C1..C6
};

Holding MakeHolding(const HeldCoefficients& values, const OrificeScales& scales) {
  Holding holding;
  const auto factors = scales.Factors();
  for (int i = 0; i < 6; ++i) {
    if (values[i]) {
      holding.scaled[i] = *values[i] * factors[i];
      holding.held.push_back(i);
    } else {
      holding.free.push_back(i);
    }
  }
  holding.linear = {holding.scaled[0], holding.scaled[1], holding.scaled[3], holding.scaled[4]};
  return holding;
}

// The message of a degenerate optimum: the weak direction(s), and the reason when there are too
// few spool positions for the exponents.
std::string DegeneracyMessage(const Identifiability& id, const SpoolGroups& groups) {
  std::ostringstream text;
  text.precision(3);
  text << "the data do not determine every coefficient: singular value ratio " << id.reciprocal_condition << " < "
       << kMinReciprocalCondition << " along " << id.unidentifiable;
  if (groups.center_m.size() < kMinSpoolPositions) {
    text << " (" << groups.center_m.size() << " spool position(s): the exponents C3, C6 need at least 3)";
  }
  return text.str();
}

double RobustScale(std::vector<double> r) {
  const std::size_t mid = r.size() / 2;
  std::nth_element(r.begin(), r.begin() + mid, r.end());
  const double median = r[mid];
  for (double& v : r) v = std::abs(v - median);
  std::nth_element(r.begin(), r.begin() + mid, r.end());
  return kMadToSigma * r[mid];
}

}  // namespace

// A floor at a tenth of the median error so one very quiet window cannot dominate.
std::vector<double> PointWeights(const FlowPoints& points, Weighting weighting, double q_scale, bool use_spread) {
  const std::size_t n = points.size();
  std::vector<double> w(n, 1.0);
  if (!use_spread) return w;
  std::vector<double> sigma(n);
  for (std::size_t i = 0; i < n; ++i) {
    sigma[i] = points.q_sem(i) / (weighting == Weighting::kRelative ? points.q_m3_per_s[i] : q_scale);
  }
  std::vector<double> sorted = sigma;
  std::nth_element(sorted.begin(), sorted.begin() + n / 2, sorted.end());
  constexpr double kMedianFloor = 0.1;
  const double floor = kMedianFloor * sorted[n / 2];
  if (!(floor > 0.0)) return w;  // no spreads (single samples): uniform
  double sum_squares = 0.0;
  for (std::size_t i = 0; i < n; ++i) {
    w[i] = 1.0 / std::max(sigma[i], floor);
    sum_squares += w[i] * w[i];
  }
  const double rms = std::sqrt(sum_squares / static_cast<double>(n));
  for (double& v : w) v /= rms;
  return w;
}

std::string ToString(Weighting weighting) { return weighting == Weighting::kRelative ? "relative" : "absolute"; }

Expected<Weighting> WeightingFromString(const std::string& text) {
  if (text == "relative") return Weighting::kRelative;
  if (text == "absolute") return Weighting::kAbsolute;
  return UsageError("expected --weighting relative or absolute, got \"" + text + "\"");
}

std::string ToString(RobustLoss loss) {
  switch (loss) {
    case RobustLoss::kNone:
      return "none";
    case RobustLoss::kHuber:
      return "huber";
    case RobustLoss::kCauchy:
      return "cauchy";
  }
  VALVEMAP_CHECK(false);
  return {};
}

Expected<RobustLoss> RobustLossFromString(const std::string& text) {
  for (const auto loss : {RobustLoss::kNone, RobustLoss::kHuber, RobustLoss::kCauchy}) {
    if (text == ToString(loss)) return loss;
  }
  return UsageError("expected --loss none, huber or cauchy, got \"" + text + "\"");
}

std::string ToString(ResolutionKind kind) {
  switch (kind) {
    case ResolutionKind::kNone:
      return "none";
    case ResolutionKind::kOtherStart:
      return "other_start";
    case ResolutionKind::kRobustLoss:
      return "robust_loss";
    case ResolutionKind::kReduced:
      return "reduced";
  }
  VALVEMAP_CHECK(false);
  return {};
}

Expected<void> OrificeFitOptions::Validate() const {
  if (!(spool_group_tolerance_m > 0.0)) return UsageError("spool group tolerance must be > 0 m");
  for (std::size_t i = 0; i < fixed.size(); ++i) {
    if (fixed[i] && !std::isfinite(*fixed[i])) {
      return UsageError(std::string("the held value of ") + kCoefficientNames[i] + " is not finite");
    }
  }
  if (std::all_of(fixed.begin(), fixed.end(), [](const auto& v) { return v.has_value(); })) {
    return UsageError("at least one coefficient must stay free, all six are held");
  }
  if (simplex_points < 7) return UsageError("the simplex needs at least 7 points");
  if (threads < 1) return UsageError("the fit needs at least 1 thread");
  if (!(density_kg_per_m3 > 0.0)) return UsageError("density must be > 0 kg/m^3");
  if (user_start) {
    for (double v : *user_start) {
      if (!std::isfinite(v)) return UsageError("the start model has a non-finite coefficient");
    }
  }
  return {};
}

namespace {

// Route stages 1-4 (the file comment of orifice_fit.h) with the coefficients `held_values`
// held; a degenerate best optimum gives way to the best identifiable one of the other starts.
OrificeFit FitOnce(const FlowPoints& points, const OrificeFitOptions& options, const HeldCoefficients& held_values) {
  OrificeFit fit;
  fit.points = points.size();
  fit.weighting = options.weighting;
  fit.loss = options.loss;
  fit.model.branch = options.branch;

  OrificeDomain& domain = fit.model.domain;
  const auto [x_min, x_max] = std::minmax_element(points.x_m.begin(), points.x_m.end());
  const auto [dp_min, dp_max] = std::minmax_element(points.dp_Pa.begin(), points.dp_Pa.end());
  const auto [q_min, q_max] = std::minmax_element(points.q_m3_per_s.begin(), points.q_m3_per_s.end());
  domain.x_min_m = *x_min;
  domain.x_max_m = *x_max;
  domain.dp_min_Pa = *dp_min;
  domain.dp_max_Pa = *dp_max;
  domain.q_min_m3_per_s = *q_min;
  domain.q_max_m3_per_s = *q_max;
  fit.scales = {domain.x_max_m, domain.dp_max_Pa, domain.q_max_m3_per_s};
  const Holding holding = MakeHolding(held_values, fit.scales);
  for (int i = 0; i < 6; ++i) fit.fixed[i] = held_values[i].has_value();
  const auto* held_linear = holding.held.empty() ? nullptr : &holding.linear;

  fit.spread_weights =
      options.spread_weights && std::any_of(points.q_sem_m3_per_s.begin(), points.q_sem_m3_per_s.end(),
                                            [](double s) { return s > 0.0; });  // empty: single samples
  // Uniform weights (single samples) go to the problems as an empty span: w_n = 1 without a
  // buffer the size of the data.
  const std::vector<double> weight =
      fit.spread_weights ? PointWeights(points, options.weighting, fit.scales.q_m3_per_s, true) : std::vector<double>{};
  auto weight_of = [&](std::size_t i) { return weight.empty() ? 1.0 : weight[i]; };
  // The exact problem, its subsample and (on data whose x wanders sample to sample) the binned
  // problem on one side; the spool groups and the curve-fit route on the other. The two sides
  // share nothing, so on large data they run on two threads (the same results as on one).
  std::optional<ScaledOrificeProblem> exact, subsampled, binned;
  auto build_problems = [&] {
    exact.emplace(points.x_m, points.dp_Pa, points.q_m3_per_s, weight, options.weighting, fit.scales);
    exact->set_threads(options.threads);
    const std::size_t stride = (points.size() + options.simplex_points - 1) / options.simplex_points;
    subsampled.emplace(points.x_m, points.dp_Pa, points.q_m3_per_s, weight, options.weighting, fit.scales, stride);
    // Each simplex evaluation costs O(distinct spool readings) (sufficient statistics): on a
    // grid or on window means that is every point; on data whose x wanders sample to sample,
    // every point binned finely in x bounds it, and Ceres then refines on the exact points.
    if (exact->spool_readings() > options.simplex_points) {
      binned = ScaledOrificeProblem::Binned(points.x_m, points.dp_Pa, points.q_m3_per_s, weight, options.weighting,
                                            fit.scales, options.simplex_points);
    }
  };
  auto group_positions = [&] {
    fit.groups = GroupSpoolPositions(points.x_m, options.spool_group_tolerance_m);
    fit.curve_route = FitCurveFitRoute(points, fit.groups);
  };
  const unsigned threads = points.size() >= ScaledOrificeProblem::kMinChunkedPoints ? options.threads : 1;
  RunChunks(2, threads, [&](std::size_t side) { side == 0 ? build_problems() : group_positions(); });
  const ScaledOrificeProblem& problem = *exact;
  const ScaledOrificeProblem& subsample = *subsampled;
  const ScaledOrificeProblem& simplex_problem = binned ? *binned : problem;
  fit.simplex_points = simplex_problem.size();

  // Starts (the map-fit acceptance, item 2).
  auto add_start = [&](std::string name, bool available, std::string note, const std::array<double, 6>& c) {
    FitStart start;
    start.name = std::move(name);
    start.available = available;
    start.note = std::move(note);
    start.start = c;
    for (int i : holding.held) start.start[i] = *held_values[i];
    fit.starts.push_back(std::move(start));
  };
  add_start("curve-fit route (eqs 3.5-3.7)", fit.curve_route.available, fit.curve_route.note, fit.curve_route.c);
  add_start("thesis S0 (Sec. 3.2.3), scaled", true, "", thesis::kSimplexStart);
  if (options.user_start) add_start(options.user_start_name, true, "", *options.user_start);

  // Simplex over the free scaled exponents with the free linear coefficients projected out;
  // simplex.x is (a3, a6) with the held ones at their values.
  std::vector<int> free_exponents;  // 0: a3, 1: a6
  for (int k = 0; k < 2; ++k) {
    if (!held_values[2 + 3 * k]) free_exponents.push_back(k);
  }
  auto exponents = [&](const std::vector<double>& free_a) {
    std::vector<double> a = {holding.scaled[2].value_or(0.0), holding.scaled[5].value_or(0.0)};
    for (std::size_t j = 0; j < free_exponents.size(); ++j) a[free_exponents[j]] = free_a[j];
    return a;
  };
  const auto simplex_objective = [&](const std::vector<double>& free_a) {
    const std::vector<double> a = exponents(free_a);
    double cost = 0.0;
    simplex_problem.ProjectLinear(a[0], a[1], &cost, held_linear);
    return cost;
  };
  for (FitStart& start : fit.starts) {
    if (!start.available) continue;
    const auto scaled = fit.scales.ScaledFromSi(start.start);
    const std::array<double, 2> start_a = {scaled[2], scaled[5]};
    std::vector<double> a;
    NelderMeadOptions nm;
    for (int k : free_exponents) {
      a.push_back(std::clamp(start_a[k], -kMaxScaledExponent, kMaxScaledExponent));
      nm.initial_step.push_back(std::max(kMinSimplexStep, thesis::kSimplexMutation * std::abs(a.back())));
      nm.lower.push_back(-kMaxScaledExponent);
      nm.upper.push_back(kMaxScaledExponent);
    }
    if (a.empty()) {  // both exponents held: the projection alone
      const double cost = simplex_objective({});
      start.simplex = {exponents({}), {Termination::kConverged, "EXPONENTS_HELD", 1, cost, cost}};
    } else {
      Expected<NelderMeadResult> simplex = MinimizeNelderMead(simplex_objective, a, nm);
      VALVEMAP_CHECK(simplex.has_value());  // nm is built above, one positive step per exponent
      start.simplex = std::move(*simplex);
      start.simplex.x = exponents(start.simplex.x);
    }
    // The linear coefficients on all points: one data pass per distinct simplex optimum.
    const FitStart* same = nullptr;
    for (const FitStart& earlier : fit.starts) {
      if (&earlier == &start) break;
      if (earlier.available && SameExponents(earlier.simplex.x, start.simplex.x)) same = &earlier;
    }
    if (same != nullptr) {
      start.simplex_c = same->simplex_c;
      start.simplex_cost = same->simplex_cost;
    } else {
      const auto p = problem.ProjectLinear(start.simplex.x[0], start.simplex.x[1], &start.simplex_cost, held_linear);
      start.simplex_c = fit.scales.SiFromScaled(p);
    }
  }

  binned.reset();  // the simplex is done: its 4 bytes a point go before the exact passes

  // Robust loss scale from the best simplex result's residuals on the subsample.
  std::size_t best_simplex = fit.starts.size();
  for (std::size_t i = 0; i < fit.starts.size(); ++i) {
    if (!fit.starts[i].available || !std::isfinite(fit.starts[i].simplex_cost)) continue;
    if (best_simplex == fit.starts.size() || fit.starts[i].simplex_cost < fit.starts[best_simplex].simplex_cost) {
      best_simplex = i;
    }
  }
  if (best_simplex == fit.starts.size()) {
    fit.summary.termination = Termination::kNoConvergence;  // "not_converged" in the document
    fit.summary.message = "no start gave a finite cost";
    return fit;
  }
  std::unique_ptr<ceres::LossFunction> loss;
  if (options.loss != RobustLoss::kNone) {
    const double sigma =
        std::max(RobustScale(subsample.Residuals(fit.scales.ScaledFromSi(fit.starts[best_simplex].simplex_c))),
                 std::numeric_limits<double>::min());
    fit.loss_scale = (options.loss == RobustLoss::kHuber ? kHuberEfficiency95 : kCauchyEfficiency95) * sigma;
    if (options.loss == RobustLoss::kHuber) {
      loss = std::make_unique<ceres::HuberLoss>(fit.loss_scale);
    } else {
      loss = std::make_unique<ceres::CauchyLoss>(fit.loss_scale);
    }
  }

  // Ceres from each distinct simplex result (starts that reached the same exponents share one
  // refinement).
  std::vector<Refinement> refinements(fit.starts.size());
  for (std::size_t i = 0; i < fit.starts.size(); ++i) {
    FitStart& start = fit.starts[i];
    if (!start.available) continue;
    std::optional<std::size_t> same;
    for (std::size_t k = 0; k < i; ++k) {
      if (fit.starts[k].available && SameExponents(fit.starts[k].simplex.x, start.simplex.x)) same = k;
    }
    refinements[i] = same
                         ? refinements[*same]
                         : RefineWithCeres(problem, loss.get(), fit.scales.ScaledFromSi(start.simplex_c), holding.held);
    start.refined_c = fit.scales.SiFromScaled(refinements[i].p);
    for (int k : holding.held) start.refined_c[k] = *held_values[k];  // exact, not via the scale
    start.identifiable = CheckIdentifiability(refinements[i].at_optimum.jtj, holding.free).identifiable;
    start.refined_cost = refinements[i].cost;
    start.ceres_termination = refinements[i].termination;
    start.ceres_iterations = refinements[i].iterations;
  }
  fit.best_start = best_simplex;
  for (std::size_t i = 0; i < fit.starts.size(); ++i) {
    if (fit.starts[i].available && std::isfinite(fit.starts[i].refined_cost) &&
        fit.starts[i].refined_cost < fit.starts[fit.best_start].refined_cost) {
      fit.best_start = i;
    }
  }
  // A degenerate best optimum: the lowest-cost identifiable one of the other starts, if any.
  if (!fit.starts[fit.best_start].identifiable) {
    std::optional<std::size_t> other;
    for (std::size_t i = 0; i < fit.starts.size(); ++i) {
      const FitStart& s = fit.starts[i];
      if (!s.available || !s.identifiable || !refinements[i].usable || !std::isfinite(s.refined_cost)) continue;
      if (!other || s.refined_cost < fit.starts[*other].refined_cost) other = i;
    }
    if (other) {
      fit.resolution = {
          ResolutionKind::kOtherStart,
          fit.starts[*other].name,
          {},
          DegeneracyMessage(CheckIdentifiability(refinements[fit.best_start].at_optimum.jtj, holding.free),
                            fit.groups) +
              " at the optimum of " + fit.starts[fit.best_start].name};
      fit.best_start = *other;
    }
  }
  const FitStart& best = fit.starts[fit.best_start];
  const Refinement& refined = refinements[fit.best_start];
  fit.model.c = best.refined_c;

  // Identifiability and uncertainty at the optimum.
  fit.identifiability = CheckIdentifiability(refined.at_optimum.jtj, holding.free);
  const double dof = static_cast<double>(points.size() - holding.free.size());
  fit.residual_sigma = std::sqrt(refined.at_optimum.cost / dof);
  if (fit.identifiability.identifiable) {
    // The shared covariance route (signal/parameter_covariance.h) over the free coefficients:
    // scaled coefficient a_i = f_i C_i, so C_i = (1 / f_i) a_i.
    const auto f = fit.scales.Factors();
    std::vector<double> scales;
    for (int i : holding.free) scales.push_back(1.0 / f[i]);
    const ParameterCovariance free =
        CovarianceFromScaledJacobian(Restricted(refined.at_optimum.jtj, holding.free), scales, refined.at_optimum.cost,
                                     static_cast<double>(points.size()));
    Matrix6 c = Matrix6::Zero();  // held: 0
    for (std::size_t i = 0; i < holding.free.size(); ++i) {
      for (std::size_t k = 0; k < holding.free.size(); ++k) {
        c(holding.free[i], holding.free[k]) =
            free.covariance(static_cast<Eigen::Index>(i), static_cast<Eigen::Index>(k));
      }
    }
    fit.covariance = c;
    for (int i = 0; i < 6; ++i) fit.standard_error[i] = std::sqrt(c(i, i));
    fit.dof = free.dof;
    for (std::size_t i = 0; i < holding.free.size(); ++i) fit.half_width_95[holding.free[i]] = free.half_width_95[i];
    for (int i = 0; i < 6; ++i) {
      for (int k = 0; k < 6; ++k) {
        const double se = fit.standard_error[i] * fit.standard_error[k];
        fit.correlation(i, k) = se > 0.0 ? c(i, k) / se : 0.0;  // 0 for a held coefficient
      }
    }
  }

  fit.summary.iterations = refined.iterations;
  fit.summary.initial_cost = refined.initial_cost;
  fit.summary.final_cost = refined.cost;
  if (!fit.identifiability.identifiable) {
    fit.summary.termination = Termination::kUnidentifiable;
    fit.summary.message = DegeneracyMessage(fit.identifiability, fit.groups);
  } else if (!refined.usable || !fit.covariance) {
    fit.summary.termination = Termination::kNoConvergence;  // a Ceres failure too
    fit.summary.message = "Ceres did not converge (" + refined.termination + ")";
  } else {
    fit.summary.termination = Termination::kConverged;
  }

  // 95 % prediction band over the data domain: parameter uncertainty (first order) plus the
  // residual scatter of a new point of typical weight.
  if (fit.covariance) {
    for (int i = 0; i < kBandGrid; ++i) {
      for (int k = 0; k < kBandGrid; ++k) {
        const double x = domain.x_min_m + (domain.x_max_m - domain.x_min_m) * i / (kBandGrid - 1);
        const double dp = domain.dp_min_Pa + (domain.dp_max_Pa - domain.dp_min_Pa) * k / (kBandGrid - 1);
        const double q = fit.model.Flow(x, dp);
        fit.band.push_back(
            {x, dp, q, PredictionHalfWidth95(fit.model, *fit.covariance, NewReadingNoise(fit, q), x, dp)});
      }
    }
  }

  // Baselines on the same points (the map-fit acceptance, item 5): the fit's and the simplex's
  // on one side, the curve-fit route's and the classical orifice's on the other, each side with
  // its own prediction buffer; on two threads for large data (the same metrics on one).
  const std::span<const double> measured = points.q_m3_per_s;
  auto metrics = [&](const std::array<double, 6>& c, std::vector<double>* predicted) {
    problem.Predict(fit.scales.ScaledFromSi(c), predicted);
    return ComputeFlowMetrics(measured, *predicted, fit.groups);
  };
  auto model_side = [&] {
    std::vector<double> predicted;
    fit.fit = metrics(fit.model.c, &predicted);
    fit.simplex = metrics(fit.starts[best_simplex].simplex_c, &predicted);
  };
  auto baseline_side = [&] {
    std::vector<double> predicted;
    if (fit.curve_route.available) fit.curve_fit = metrics(fit.curve_route.c, &predicted);
    // Classical orifice, eq 3.2 with A = w x: Q = (Cd w) h, h = x sqrt(2 dP / rho); Cd w by
    // linear least squares under the same weighting.
    fit.turbulent_model.density_kg_per_m3 = options.density_kg_per_m3;
    fit.turbulent_model.cd_w_m = 1.0;
    double num = 0.0, den = 0.0;
    std::vector<double>& h = predicted;  // the buffer of the metrics above, reused
    h.resize(points.size());
    for (std::size_t i = 0; i < points.size(); ++i) {
      h[i] = fit.turbulent_model.Flow(points.x_m[i], points.dp_Pa[i]);
      const double s = weight_of(i) / (options.weighting == Weighting::kRelative ? points.q_m3_per_s[i] : 1.0);
      const double target =
          options.weighting == Weighting::kRelative ? weight_of(i) : weight_of(i) * points.q_m3_per_s[i];
      num += s * h[i] * target;
      den += s * h[i] * s * h[i];
    }
    fit.turbulent_model.cd_w_m = num / den;
    for (double& v : h) v *= fit.turbulent_model.cd_w_m;
    fit.turbulent = ComputeFlowMetrics(measured, h, fit.groups);
  };
  RunChunks(2, threads, [&](std::size_t side) { side == 0 ? model_side() : baseline_side(); });
  return fit;
}

// The exponential terms a reduction can remove, the one the weak direction `weakest` (over the
// free coefficients `free`, indices into C1..C6) leans on most first, then the other, then both: (C2, C3) is m(x)'s
// term, (C5, C6) b(x)'s (eq 3.8).
std::vector<std::vector<int>> ReductionOrder(const std::vector<double>& weakest_free, const std::vector<int>& free) {
  std::array<double, 6> weakest{};
  for (std::size_t k = 0; k < free.size(); ++k) weakest[free[k]] = weakest_free[k];
  const std::vector<int> slope_term = {1, 2}, intercept_term = {4, 5};
  const double on_slope = weakest[1] * weakest[1] + weakest[2] * weakest[2];
  const double on_intercept = weakest[4] * weakest[4] + weakest[5] * weakest[5];
  std::vector<std::vector<int>> order = {slope_term, intercept_term};
  if (on_intercept > on_slope) std::swap(order[0], order[1]);
  order.push_back({1, 2, 4, 5});
  return order;
}

}  // namespace

double NewReadingNoise(const OrificeFit& fit, double q_m3_per_s) {
  return fit.residual_sigma * (fit.weighting == Weighting::kRelative ? q_m3_per_s : fit.scales.q_m3_per_s);
}

Expected<OrificeFit> FitModifiedOrifice(const FlowPoints& points, const OrificeFitOptions& options) {
  if (auto valid = options.Validate(); !valid) return std::unexpected(valid.error());
  constexpr std::size_t kMinPoints = 7;  // six coefficients and one degree of freedom
  if (points.size() < kMinPoints) {
    return BadInput("expected at least 7 operating points for six coefficients, got " + std::to_string(points.size()));
  }
  OrificeFit fit = FitOnce(points, options, options.fixed);
  if (fit.summary.termination != Termination::kUnidentifiable) return fit;

  // Every start degenerate: the huber loss (meter spikes can pull an optimum onto a vanishing
  // term), then the reduced models; the first converged, identifiable one is the model.
  const std::string reason = fit.summary.message + " at the optimum of " + fit.starts[fit.best_start].name;
  auto resolved = [&](OrificeFit candidate, ResolutionKind kind, std::vector<std::string> removed) {
    candidate.resolution = {kind, candidate.starts[candidate.best_start].name, std::move(removed), reason};
    return candidate;
  };
  if (options.loss != RobustLoss::kHuber) {
    OrificeFitOptions robust = options;
    robust.loss = RobustLoss::kHuber;
    OrificeFit candidate = FitOnce(points, robust, options.fixed);
    if (candidate.summary.IsSolutionUsable()) {
      return resolved(std::move(candidate), ResolutionKind::kRobustLoss, {});
    }
  }
  bool reduced_tried = false;
  if (fit.groups.center_m.size() >= kMinSpoolPositions) {
    for (const std::vector<int>& term :
         ReductionOrder(fit.identifiability.weakest, MakeHolding(options.fixed, fit.scales).free)) {
      HeldCoefficients held = options.fixed;
      const bool user_held = std::any_of(term.begin(), term.end(), [&](int i) { return held[i].has_value(); });
      for (int i : term) held[i] = 0.0;
      if (user_held || std::all_of(held.begin(), held.end(), [](const auto& v) { return v.has_value(); })) {
        continue;  // a term with a coefficient the user holds stays; one coefficient must stay free
      }
      reduced_tried = true;
      OrificeFit candidate = FitOnce(points, options, held);
      if (!candidate.summary.IsSolutionUsable()) continue;
      std::vector<std::string> removed;
      for (int i : term) {
        candidate.fixed[i] = false;
        candidate.removed[i] = true;
        removed.push_back(kCoefficientNames[i]);
      }
      return resolved(std::move(candidate), ResolutionKind::kReduced, std::move(removed));
    }
  }
  std::string tried = "the other starts";
  if (options.loss != RobustLoss::kHuber) tried += reduced_tried ? ", the huber loss" : " and the huber loss";
  if (reduced_tried) tried += " and every reduced model";
  fit.summary.message += " - unresolved: " + tried + " are degenerate too";
  return fit;
}

}  // namespace valvemap
