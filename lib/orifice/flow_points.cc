#include "orifice/flow_points.h"

#include <cmath>
#include <sstream>

namespace valvemap {
namespace {

std::string Number(double v) {
  std::ostringstream text;
  text.precision(6);
  text << v;
  return text.str();
}

}  // namespace

void FlowPoints::Reserve(std::size_t n) {
  x_m.reserve(n);
  dp_Pa.reserve(n);
  q_m3_per_s.reserve(n);
  q_sem_m3_per_s.reserve(n);
  count.reserve(n);
}

void FlowPoints::Add(double x, double dp, double q, double q_sem, std::size_t samples) {
  x_m.push_back(x);
  dp_Pa.push_back(dp);
  q_m3_per_s.push_back(q);
  q_sem_m3_per_s.push_back(q_sem);
  count.push_back(samples);
}

Expected<FlowPointSource> AppendFlowPoints(const Recording& recording,
                                           const FlowPointOptions& options, FlowPoints* points,
                                           std::vector<std::string>* warnings) {
  const std::string& file = recording.source;
  const auto x = recording.Values(Role::kSpool);
  const auto dp = recording.Values(Role::kPressureDrop);
  const auto q = recording.Values(Role::kFlow);
  const auto t = recording.Values(Role::kTime);
  if (x.empty() || dp.empty() || q.empty()) {
    return BadInput(file + ": expected columns for roles x, dp (or p1 and p2) and q");
  }
  if (!options.samples && t.empty()) {
    return BadInput(file + ": expected a time column (role t) to find steady windows; "
                    "or fit every sample with --samples");
  }
  FlowPointSource source;
  source.file = file;
  source.rows = x.size();

  // A spool at rest reads a little below zero through LVDT noise: only x below minus the
  // window tolerance counts as the meter-out side; readings in [-tol, 0] count as closed.
  const double closed_m = options.windows.x_tolerance_m;
  std::size_t negative_x = 0;
  for (double v : x) negative_x += v < -closed_m;
  if (negative_x > 0 && !options.branch) {
    return BadInput(file + ": " + std::to_string(negative_x) +
                    " rows have x < 0 (the meter-out side); choose --branch positive, negative "
                    "(fit the x < 0 side on |x|) or mirrored (both sides on |x|)");
  }
  const OrificeBranch branch = options.branch.value_or(OrificeBranch::kPositive);
  // The flow sign on each side: a meter may read signed flow (negative on the meter-out side)
  // or its magnitude. Each side must be one or the other.
  auto side_sign = [&](bool negative_side) -> Expected<double> {
    bool any_positive = false, any_negative = false;
    for (std::size_t i = 0; i < x.size(); ++i) {
      if ((x[i] < -closed_m) != negative_side || (x[i] <= 0.0 && x[i] >= -closed_m)) continue;
      any_positive |= q[i] > 0.0;
      any_negative |= q[i] < 0.0;
    }
    if (!negative_side && any_negative) {
      for (std::size_t i = 0; i < x.size(); ++i) {
        if (x[i] > 0.0 && q[i] < 0.0) {
          return BadInput(file + ": data row " + std::to_string(i + 1) +
                          ": expected Q >= 0 at x > 0 (meter-in), got Q = " + Number(q[i]) +
                          " m^3/s");
        }
      }
    }
    if (negative_side && any_positive && any_negative) {
      return BadInput(file + ": expected one flow sign on the x < 0 side (signed or magnitude), "
                      "found both");
    }
    return any_negative ? -1.0 : 1.0;
  };
  const bool use_positive = branch != OrificeBranch::kNegative;
  const bool use_negative = branch != OrificeBranch::kPositive;
  double positive_sign = 1.0, negative_sign = 1.0;
  if (use_positive) {
    auto sign = side_sign(false);
    if (!sign) return std::unexpected(sign.error());
    positive_sign = *sign;
  }
  if (use_negative) {
    auto sign = side_sign(true);
    if (!sign) return std::unexpected(sign.error());
    negative_sign = *sign;
  }

  // Rows on the chosen branch, in branch coordinates (x >= 0, Q >= 0).
  std::vector<double> tk, xk, dpk, qk;
  tk.reserve(x.size());
  xk.reserve(x.size());
  dpk.reserve(x.size());
  qk.reserve(x.size());
  for (std::size_t i = 0; i < x.size(); ++i) {
    const bool negative = x[i] < 0.0;
    const bool closed = x[i] == 0.0 || (negative && x[i] >= -closed_m);
    if (closed || (negative ? !use_negative : !use_positive) || q[i] == 0.0) {
      ++source.dropped_branch;
      continue;
    }
    if (!(dp[i] > 0.0)) {
      ++source.dropped_dp;
      continue;
    }
    if (!t.empty()) tk.push_back(t[i]);
    xk.push_back(std::abs(x[i]));
    dpk.push_back(dp[i]);
    qk.push_back(q[i] * (negative ? negative_sign : positive_sign));
  }
  if (source.dropped_dp > 0) {
    warnings->push_back(file + ": " + std::to_string(source.dropped_dp) +
                        " rows with dP <= 0 Pa dropped (eq 3.8 needs dP > 0)");
  }
  if (source.dropped_branch > 0) {
    warnings->push_back(file + ": " + std::to_string(source.dropped_branch) +
                        " rows at x = 0, Q = 0 or on the other branch dropped");
  }

  if (options.samples) {
    points->Reserve(points->size() + xk.size());
    for (std::size_t i = 0; i < xk.size(); ++i) points->Add(xk[i], dpk[i], qk[i], 0.0, 1);
    source.points = xk.size();
  } else {
    const auto windows = FindSteadyWindows(tk, xk, dpk, qk, options.windows);
    source.windows = windows.size();
    for (const SteadyWindow& w : windows) {
      points->Add(w.x_mean_m, w.dp_mean_Pa, w.q_mean_m3_per_s,
                  w.q_spread_m3_per_s / std::sqrt(static_cast<double>(w.count)), w.count);
    }
    source.points = windows.size();
  }
  if (source.points == 0) {
    // A file can hold nothing usable (e.g. flows below the meter's resolution, thesis
    // Fig. 3.3): the fit goes on with the other files; too few points overall is the fit's error.
    warnings->push_back(file + (xk.empty() ? ": no usable rows (x != 0, dP > 0, Q != 0 on the branch)"
                                           : options.samples ? ": no usable rows"
                                           : ": no steady window found (x and dP held for at least " +
                                                 Number(options.windows.min_duration_s) +
                                                 " s); fit every sample with --samples"));
  }
  return source;
}

}  // namespace valvemap
