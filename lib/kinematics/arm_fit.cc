#include "kinematics/arm_fit.h"

#include <ceres/ceres.h>

#include <Eigen/Dense>
#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>
#include <span>
#include <sstream>

#include "kinematics/arm_kinematics.h"
#include "signal/centred_slope.h"
#include "signal/ceres_summary.h"

namespace valvemap {
namespace {

constexpr int kParameters = 4;
constexpr double kDegree_rad = std::numbers::pi / 180.0;
// Fewer samples cannot carry four parameters and a centred slope.
constexpr std::size_t kMinSamples = 8;
// A span of angles below this gives no curvature of l_AB(theta) to fit.
constexpr double kMinSpan_rad = 1.0 * kDegree_rad;
// Scale of the angle offset: its effect on l_AB per radian is of the order of the lengths' per
// metre of their own size (the moment arm is ~ l_BC l_AC / l_AB).
constexpr double kAngleScale_rad = 1.0;

// Angle residuals of one recording: theta*(cyl + lvdt_zero) + offset - theta (eqs 4.2, 4.11
// inverted). The LVDT is the regressor and the RVDT the response: the regressor's noise biases
// a nonlinear least-squares fit by ~ its variance times the curvature, and 10 um on ~0.1 m/rad
// of moment arm is a hundredth of the RVDT's 0.05 deg; the other way round, that bias reaches the
// lengths' own standard errors in a minute of 1 kHz samples.
struct AngleResidual {
  explicit AngleResidual(const ArmRecording& r) : recording(&r) {}
  template <typename T>
  bool operator()(const T* p, T* residuals) const {
    for (std::size_t k = 0; k < recording->theta_rad.size(); ++k) {
      const T l_ab = T(recording->cylinder_m[k]) + p[kLvdtZero];
      residuals[k] = ThetaStarFromCylinderLength(p[kLbc], p[kLac], l_ab) + p[kAngleOffset] - T(recording->theta_rad[k]);
    }
    return true;
  }
  const ArmRecording* recording;
};

// The algebraic start (see the header): (cyl + z)^2 = A + c1 sin theta + c2 cos theta with
// A = l_BC^2 + l_AC^2, c1 = B cos offset, c2 = -B sin offset, B = 2 l_BC l_AC, solved as
// cyl^2 = -2 z cyl + (A - z^2) + c1 sin theta + c2 cos theta. Its l_BC + l_AC = sqrt(A + B) is
// well determined, |l_BC - l_AC| = sqrt(A - B) is not (A - B is a small difference of two
// estimates, often negative): the starts take it from the algebra and from kDifferenceStarts
// fractions of the sum, because l_BC = l_AC is a saddle of the cost (the two links swap there)
// that a descent from it never leaves.
constexpr double kDifferenceStarts[] = {0.05, 0.15, 0.3};

std::vector<std::array<double, kParameters>> Starts(const std::vector<ArmRecording>& recordings, LongerLink longer) {
  std::size_t n = 0;
  for (const ArmRecording& r : recordings) n += r.theta_rad.size();
  Eigen::MatrixXd design(static_cast<Eigen::Index>(n), 4);
  Eigen::VectorXd target(static_cast<Eigen::Index>(n));
  Eigen::Index row = 0;
  for (const ArmRecording& r : recordings) {
    for (std::size_t k = 0; k < r.theta_rad.size(); ++k, ++row) {
      design.row(row) << -2.0 * r.cylinder_m[k], 1.0, std::sin(r.theta_rad[k]), std::cos(r.theta_rad[k]);
      target(row) = r.cylinder_m[k] * r.cylinder_m[k];
    }
  }
  const Eigen::Vector4d c = design.colPivHouseholderQr().solve(target);
  const double zero = c(0);
  const double a = c(1) + zero * zero;
  const double b = std::hypot(c(2), c(3));
  const double offset = std::atan2(-c(3), c(2));
  const double sum = std::sqrt(std::max(a + b, 0.0));  // l_BC + l_AC
  std::vector<double> differences = {std::sqrt(std::max(a - b, 0.0))};
  for (const double fraction : kDifferenceStarts) differences.push_back(fraction * sum);
  std::vector<std::array<double, kParameters>> starts;
  for (const double difference : differences) {
    const double long_link = 0.5 * (sum + difference), short_link = 0.5 * (sum - difference);
    starts.push_back(longer == LongerLink::kAc ? std::array<double, kParameters>{short_link, long_link, zero, offset}
                                               : std::array<double, kParameters>{long_link, short_link, zero, offset});
  }
  return starts;
}

Expected<void> CheckRecording(const ArmRecording& r) {
  if (r.theta_rad.size() != r.cylinder_m.size() || r.theta_rad.size() < kMinSamples) {
    return BadInput(r.name + ": expected at least " + std::to_string(kMinSamples) +
                    " samples of both the angle (theta) and the cylinder LVDT (cyl)");
  }
  if (!(std::isfinite(r.ts_s) && r.ts_s > 0.0)) return BadInput(r.name + ": expected a positive sample period");
  for (std::size_t k = 0; k < r.theta_rad.size(); ++k) {
    if (!std::isfinite(r.theta_rad[k]) || !std::isfinite(r.cylinder_m[k])) {
      return BadInput(r.name + ": sample " + std::to_string(k + 1) + ": expected finite theta and cyl");
    }
  }
  return {};
}

}  // namespace

Expected<void> ArmFitOptions::Validate() const {
  if (!(determined_fraction > 0.0 && determined_fraction < 1.0)) {
    return UsageError("--determined-pct: expected a percentage above 0 and below 100");
  }
  if (slope_half_window < 1) return UsageError("--slope-half-window: expected at least 1 sample");
  if (max_iterations < 1) return UsageError("max_iterations: expected at least 1 iteration");
  if (range_rad &&
      !((*range_rad)[0] < (*range_rad)[1] && std::isfinite((*range_rad)[0]) && std::isfinite((*range_rad)[1]))) {
    return UsageError("--range-deg: expected MIN,MAX with MIN < MAX");
  }
  return {};
}

std::string ArmFit::Undetermined() const {
  std::string names;
  for (const ArmParameterEstimate& p : parameters) {
    if (!p.determined) names += (names.empty() ? "" : ", ") + p.label;
  }
  return names;
}

Expected<ArmFit> FitArmKinematics(const std::vector<ArmRecording>& recordings, const ArmFitOptions& options) {
  if (Expected<void> valid = options.Validate(); !valid) return std::unexpected(valid.error());
  if (recordings.empty()) return UsageError("expected at least one recording of the arm moving");
  ArmFit fit;
  fit.recorded_min_rad = recordings.front().theta_rad.empty() ? 0.0 : recordings.front().theta_rad.front();
  fit.recorded_max_rad = fit.recorded_min_rad;
  for (const ArmRecording& r : recordings) {
    if (Expected<void> ok = CheckRecording(r); !ok) return std::unexpected(ok.error());
    const auto [low, high] = std::minmax_element(r.theta_rad.begin(), r.theta_rad.end());
    fit.recorded_min_rad = std::min(fit.recorded_min_rad, *low);
    fit.recorded_max_rad = std::max(fit.recorded_max_rad, *high);
    fit.samples += r.theta_rad.size();
  }
  if (fit.recorded_max_rad - fit.recorded_min_rad < kMinSpan_rad) {
    return BadInput(recordings.front().name + ": the arm angle spans less than 1 deg: nothing to fit eq 4.11 to");
  }
  fit.range_from_recordings = !options.range_rad.has_value();
  fit.theta_min_rad = options.range_rad ? (*options.range_rad)[0] : fit.recorded_min_rad;
  fit.theta_max_rad = options.range_rad ? (*options.range_rad)[1] : fit.recorded_max_rad;

  // The least-squares solve from each start; the lowest cost wins (the first on a tie).
  std::array<double, kParameters> p{};
  double best_cost = std::numeric_limits<double>::infinity();
  ceres::Solver::Summary summary;
  for (const std::array<double, kParameters>& start : Starts(recordings, options.longer_link)) {
    std::array<double, kParameters> q = start;
    ceres::Problem problem;
    for (const ArmRecording& r : recordings) {
      auto* cost = new ceres::AutoDiffCostFunction<AngleResidual, ceres::DYNAMIC, kParameters>(
          new AngleResidual(r), static_cast<int>(r.theta_rad.size()));
      problem.AddResidualBlock(cost, nullptr, q.data());
    }
    // Lengths stay positive (eq 4.11 needs them); the bound is far below any arm.
    for (const int i : {kLbc, kLac}) problem.SetParameterLowerBound(q.data(), i, 1e-6);
    ceres::Solver::Options solver;
    solver.linear_solver_type = ceres::DENSE_QR;
    solver.max_num_iterations = options.max_iterations;
    solver.function_tolerance = 1e-14;
    solver.parameter_tolerance = 1e-12;
    solver.gradient_tolerance = 0.0;  // relative tests end the solve (see stage/response_fit.cc)
    solver.num_threads = 1;           // deterministic
    ceres::Solver::Summary this_summary;
    ceres::Solve(solver, &problem, &this_summary);
    if (this_summary.IsSolutionUsable() && this_summary.final_cost < best_cost) {
      best_cost = this_summary.final_cost;
      p = q;
      summary = this_summary;
    }
  }
  fit.summary = SummaryFromCeres(summary);

  const std::array<const char*, kParameters> names = {"l_bc_m", "l_ac_m", "lvdt_zero_m", "angle_offset_rad"};
  const std::array<const char*, kParameters> labels = {"l_BC", "l_AC", "LVDT zero", "angle offset theta - theta*"};
  std::vector<double> scales;
  for (int i = 0; i < kParameters; ++i) {
    ArmParameterEstimate& e = fit.parameters[static_cast<std::size_t>(i)];
    e.name = names[static_cast<std::size_t>(i)];
    e.label = labels[static_cast<std::size_t>(i)];
    e.value = p[static_cast<std::size_t>(i)];
    e.scale = i == kAngleOffset ? kAngleScale_rad : std::max(std::abs(e.value), 1e-6);
    scales.push_back(e.scale);
  }

  // Residuals and the Jacobian at the optimum, scaled (signal/identifiability.h).
  Eigen::Matrix4d scaled_jtj = Eigen::Matrix4d::Zero();
  double sum_squares = 0.0;
  std::vector<std::vector<double>> residuals;
  for (const ArmRecording& r : recordings) {
    const AngleResidual functor(r);
    const std::size_t n = r.theta_rad.size();
    std::vector<ceres::Jet<double, kParameters>> jet_p(kParameters), jet_r(n);
    for (int i = 0; i < kParameters; ++i) {
      jet_p[static_cast<std::size_t>(i)] = ceres::Jet<double, kParameters>(p[static_cast<std::size_t>(i)], i);
    }
    functor(jet_p.data(), jet_r.data());
    residuals.emplace_back(n);
    for (std::size_t k = 0; k < n; ++k) {
      Eigen::Vector4d row = jet_r[k].v;
      for (int i = 0; i < kParameters; ++i) row(i) *= scales[static_cast<std::size_t>(i)];
      scaled_jtj += row * row.transpose();
      residuals.back()[k] = jet_r[k].a;
      sum_squares += jet_r[k].a * jet_r[k].a;
    }
  }
  fit.angle_rms_rad = std::sqrt(sum_squares / static_cast<double>(fit.samples));
  fit.identifiability = CheckIdentifiability(scaled_jtj, {names.begin(), names.end()});

  // The weakest direction in the parameters' words, and what moving along it does to l_AB.
  const Eigen::SelfAdjointEigenSolver<Eigen::Matrix4d> eigen(scaled_jtj);
  Eigen::Vector4d weakest = eigen.eigenvectors().col(0);
  Eigen::Index lead = 0;
  weakest.cwiseAbs().maxCoeff(&lead);
  if (weakest(lead) < 0.0) weakest = -weakest;
  std::vector<int> order = {0, 1, 2, 3};
  std::stable_sort(order.begin(), order.end(),
                   [&](int a, int b) { return std::abs(weakest(a)) > std::abs(weakest(b)); });
  std::ostringstream combination;
  combination.precision(2);
  for (const int i : order) {
    constexpr double kShownComponent = 0.1;  // as signal/identifiability.h shows directions
    if (std::abs(weakest(i)) < kShownComponent) continue;
    if (combination.tellp() > 0) combination << " ";
    combination << std::showpos << std::fixed << weakest(i) << std::noshowpos << " "
                << labels[static_cast<std::size_t>(i)];
  }
  fit.weakest_combination = combination.str();
  fit.weakest_rms_change_rad =
      options.determined_fraction * std::sqrt(std::max(eigen.eigenvalues()(0), 0.0) / static_cast<double>(fit.samples));

  if (fit.identifiability.identifiable && fit.samples > static_cast<std::size_t>(kParameters)) {
    const std::vector<std::span<const double>> views(residuals.begin(), residuals.end());
    fit.uncertainty = CovarianceFromScaledJacobian(scaled_jtj, scales, sum_squares, static_cast<double>(fit.samples),
                                                   ResidualVarianceInflation(views));
    for (std::size_t i = 0; i < fit.parameters.size(); ++i) {
      ArmParameterEstimate& e = fit.parameters[i];
      e.relative_half_width_95 = fit.uncertainty->half_width_95[i] / e.scale;
      e.determined = e.relative_half_width_95 <= options.determined_fraction;
      if (e.determined) {
        e.standard_error = fit.uncertainty->standard_errors[i];
        e.half_width_95 = fit.uncertainty->half_width_95[i];
      }
    }
  }

  // Fig. 4.6: eq 4.21 on the differentiated RVDT against the differentiated LVDT.
  std::vector<double> measured, predicted;
  for (const ArmRecording& r : recordings) {
    ArmVelocityTrace trace{r.name, r.ts_s, CentredSlope(r.cylinder_m, r.ts_s, options.slope_half_window), {}, {}};
    const std::vector<double> theta_dot = CentredSlope(r.theta_rad, r.ts_s, options.slope_half_window);
    for (std::size_t k = 0; k < theta_dot.size(); ++k) {
      trace.predicted_m_per_s.push_back(
          CylinderVelocity(p[kLbc], p[kLac], r.theta_rad[k] - p[kAngleOffset], theta_dot[k]));
    }
    trace.quality = EvaluateFit(trace.measured_m_per_s, trace.predicted_m_per_s);
    measured.insert(measured.end(), trace.measured_m_per_s.begin(), trace.measured_m_per_s.end());
    predicted.insert(predicted.end(), trace.predicted_m_per_s.begin(), trace.predicted_m_per_s.end());
    fit.traces.push_back(std::move(trace));
  }
  fit.velocity = EvaluateFit(measured, predicted);
  return fit;
}

}  // namespace valvemap
