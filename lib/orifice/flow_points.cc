#include "orifice/flow_points.h"

#include <algorithm>
#include <cmath>
#include <cstdint>

#include "base/number_text.h"
#include "orifice/orifice_model_file.h"

namespace valvemap {
namespace {

// "1 row", "2 rows".
std::string Count(std::size_t n, const std::string& noun) {
  return std::to_string(n) + " " + noun + (n == 1 ? "" : "s");
}

}  // namespace

void FlowPoints::Reserve(std::size_t n) {
  x_m.reserve(n);
  dp_Pa.reserve(n);
  q_m3_per_s.reserve(n);
  if (!count.empty()) {
    q_sem_m3_per_s.reserve(n);
    count.reserve(n);
  }
}

void FlowPoints::Add(double x, double dp, double q, double q_sem, std::size_t samples) {
  if (count.empty()) {  // the single samples so far get their 0 and 1
    q_sem_m3_per_s.assign(x_m.size(), 0.0);
    count.assign(x_m.size(), 1);
  }
  x_m.push_back(x);
  dp_Pa.push_back(dp);
  q_m3_per_s.push_back(q);
  q_sem_m3_per_s.push_back(q_sem);
  count.push_back(samples);
}

void FlowPoints::AddSample(double x, double dp, double q) {
  x_m.push_back(x);
  dp_Pa.push_back(dp);
  q_m3_per_s.push_back(q);
  if (!count.empty()) {
    q_sem_m3_per_s.push_back(0.0);
    count.push_back(1);
  }
}

namespace {

// The values of `recording`'s column with `role` (which it has), moved out.
std::vector<double> TakeValues(Recording* recording, Role role) {
  const auto column = std::find_if(recording->columns.begin(), recording->columns.end(),
                                   [role](const Column& c) { return c.role == role; });
  VALVEMAP_CHECK(column != recording->columns.end());
  return std::move(column->values);
}

// Both AppendFlowPoints: `movable` (null, or `recording` itself) may give up its columns.
Expected<FlowPointSource> AppendPoints(const Recording& recording, Recording* movable, const FlowPointOptions& options,
                                       FlowPoints* points, std::vector<std::string>* warnings) {
  if (Expected<void> valid = options.Validate(); !valid) return std::unexpected(valid.error());
  const std::string& file = recording.source;
  const auto x = recording.Values(Role::kSpool);
  const auto dp = recording.Values(Role::kPressureDrop);
  const auto q = recording.Values(Role::kFlow);
  const auto t = recording.Values(Role::kTime);
  if (x.empty() || dp.empty() || q.empty()) {
    return BadInput(file + ": expected columns for roles x, dp (or p1 and p2) and q");
  }
  if (!options.samples && t.empty()) {
    return BadInput(file +
                    ": expected a time column (role t) to find steady windows; "
                    "or fit every sample with --samples");
  }
  FlowPointSource source;
  source.file = file;
  source.rows = x.size();

  // Usable rows: an open spool, a flow reading and dP > 0. A spool at rest reads a little
  // either side of zero through LVDT noise: |x| <= the window tolerance counts as closed.
  const double closed_m = options.windows.x_tolerance_m;
  std::size_t closed = 0, no_flow = 0;
  std::optional<std::size_t> first_bad_dp;
  VALVEMAP_CHECK(x.size() < (std::size_t{1} << 32));
  std::vector<std::uint32_t> usable;  // row indices
  usable.reserve(x.size());
  for (std::size_t i = 0; i < x.size(); ++i) {
    if (std::abs(x[i]) <= closed_m) {
      ++closed;
    } else if (q[i] == 0.0) {
      ++no_flow;  // at or below the meter's resolution (thesis Fig. 3.3 note)
    } else if (!(dp[i] > 0.0)) {
      if (!first_bad_dp) first_bad_dp = i;
      ++source.dropped_dp;
    } else {
      usable.push_back(static_cast<std::uint32_t>(i));
    }
  }

  // The samples fitted: every usable row, or those of the steady windows found among them
  // (samples outside the windows, e.g. start-up transients, do not matter).
  const std::size_t usable_rows = usable.size();
  std::vector<SteadyWindow> windows;
  std::vector<std::uint32_t> fitted;
  std::size_t not_held = 0;
  if (options.samples && options.held_spool) {
    std::vector<double> tk, xk, dpk, qk;
    for (std::vector<double>* v : {&tk, &xk, &dpk, &qk}) v->reserve(usable.size());
    for (const std::uint32_t i : usable) {
      tk.push_back(t.empty() ? 0.0 : t[i]);
      xk.push_back(x[i]);
      dpk.push_back(dp[i]);
      qk.push_back(q[i]);
    }
    const std::vector<bool> held = HeldSpoolSamples(tk, xk, dpk, qk, options.windows);
    for (std::size_t k = 0; k < usable.size(); ++k) {
      if (held[k]) fitted.push_back(usable[k]);
    }
    not_held = usable.size() - fitted.size();
  } else if (options.samples) {
    fitted = std::move(usable);
  } else {
    std::vector<double> tk, xk, dpk, qk;
    for (std::vector<double>* v : {&tk, &xk, &dpk, &qk}) v->reserve(usable.size());
    for (const std::uint32_t i : usable) {
      tk.push_back(t[i]);
      xk.push_back(x[i]);
      dpk.push_back(dp[i]);
      qk.push_back(q[i]);
    }
    windows = FindSteadyWindows(tk, xk, dpk, qk, options.windows);
    for (SteadyWindow& w : windows) {
      for (std::size_t k = w.begin; k < w.end; ++k) fitted.push_back(usable[k]);
    }
  }

  // Sides (the map-fit acceptance, item 6). Without --branch the data must be meter-in: the first fitted
  // sample at x < 0 is the error. The meter may read signed flow (negative on the meter-out
  // side) or its magnitude, one or the other on each side; on the meter-in side Q > 0.
  const auto negative = [&](std::uint32_t i) { return x[i] < 0.0; };
  const std::size_t fitted_negative = static_cast<std::size_t>(std::count_if(fitted.begin(), fitted.end(), negative));
  if (fitted_negative > 0 && !options.branch) {
    const std::uint32_t i = *std::find_if(fitted.begin(), fitted.end(), negative);
    return BadInput(recording.CellLocation(i, Role::kSpool) + ": expected x > 0 (meter-in) without --branch, got x = " +
                    SixDigits(x[i] * 1e3) + " mm (" + Count(fitted_negative, "fitted sample") +
                    " on the x < 0 side); choose --branch positive, negative (fit the x < 0 "
                    "side on |x|) or mirrored (both sides on |x|)");
  }
  const OrificeBranch branch = options.branch.value_or(OrificeBranch::kPositive);
  const bool use_positive = branch != OrificeBranch::kNegative;
  const bool use_negative = branch != OrificeBranch::kPositive;
  double negative_sign = 1.0;
  std::optional<std::uint32_t> first_negative_side;
  for (const std::uint32_t i : fitted) {
    if (!negative(i)) {
      if (use_positive && q[i] < 0.0) {
        return BadInput(recording.CellLocation(i, Role::kFlow) +
                        ": expected Q > 0 at x > 0 (meter-in), got Q = " + SixDigits(q[i] * 6e4) + " L/min");
      }
      continue;
    }
    if (!use_negative) continue;
    if (!first_negative_side) {
      first_negative_side = i;
      negative_sign = q[i] < 0.0 ? -1.0 : 1.0;
    } else if ((q[i] < 0.0) != (negative_sign < 0.0)) {
      return BadInput(
          recording.CellLocation(i, Role::kFlow) +
          ": expected one flow sign on the x < 0 side (signed or magnitude), got Q = " + SixDigits(q[i] * 6e4) +
          " L/min after Q = " + SixDigits(q[*first_negative_side] * 6e4) + " L/min at line " +
          std::to_string(recording.Locate(*first_negative_side, *recording.Find(Role::kFlow)).line));
    }
  }

  // The points, in branch coordinates (x > 0, Q > 0).
  const auto on_branch = [&](double x_m) { return x_m < 0.0 ? use_negative : use_positive; };
  const auto flow = [&](double x_m, double q_m3_per_s) { return x_m < 0.0 ? negative_sign * q_m3_per_s : q_m3_per_s; };
  std::size_t other_branch = 0;
  if (options.samples && movable != nullptr && points->size() == 0 && fitted.size() == x.size() &&
      fitted_negative == 0 && use_positive) {
    // Every row a point as read: x > 0, so |x| = x, and Q on the meter-in side as read.
    points->x_m = TakeValues(movable, Role::kSpool);
    points->dp_Pa = TakeValues(movable, Role::kPressureDrop);
    points->q_m3_per_s = TakeValues(movable, Role::kFlow);
    source.points = points->size();
  } else if (options.samples) {
    points->Reserve(points->size() + fitted.size());
    for (const std::uint32_t i : fitted) {
      if (!on_branch(x[i])) {
        ++other_branch;
        continue;
      }
      points->AddSample(std::abs(x[i]), dp[i], flow(x[i], q[i]));
      ++source.points;
    }
  } else {
    source.windows = windows.size();
    for (const SteadyWindow& w : windows) {
      if (!on_branch(w.x_mean_m)) {
        other_branch += w.end - w.begin;
        continue;
      }
      points->Add(std::abs(w.x_mean_m), w.dp_mean_Pa, flow(w.x_mean_m, w.q_mean_m3_per_s),
                  w.q_spread_m3_per_s / std::sqrt(static_cast<double>(w.count)), w.count);
      ++source.points;
    }
  }
  source.dropped_branch = closed + no_flow + other_branch + not_held;

  if (closed + no_flow > 0) {
    std::string text = file + ": dropped ";
    if (closed > 0) {
      text += Count(closed, "row") + " with |x| <= " + SixDigits(closed_m * 1e3) +
              " mm (closed spool: LVDT noise, within the window x tolerance)";
    }
    if (no_flow > 0) {
      text += std::string(closed > 0 ? ", " : "") + Count(no_flow, "row") + " with Q = 0 (" + options.zero_flow_reason +
              ")";
    }
    warnings->push_back(text);
  }
  if (first_bad_dp) {
    warnings->push_back(recording.CellLocation(*first_bad_dp, Role::kPressureDrop) + ": " +
                        Count(source.dropped_dp, "row") +
                        " with dP <= 0 Pa dropped, the first here (eq 3.8 needs dP > 0)");
  }
  if (not_held > 0) {
    warnings->push_back(file + ": " + Count(not_held, "sample") + " while the spool was not held for " +
                        SixDigits(kHeldSpoolMinimum_s) + " s (--held-spool) dropped");
  }
  if (other_branch > 0) {
    warnings->push_back(file + ": " + Count(other_branch, "fitted sample") +
                        " on the other side of the spool (--branch " + ToString(branch) + ") dropped");
  }
  if (source.points == 0) {
    // A file can hold nothing usable (e.g. flows below the meter's resolution, thesis
    // Fig. 3.3): the fit goes on with the other files; too few points overall is the fit's error.
    if (usable_rows == 0) {
      warnings->push_back(file + ": no usable rows (|x| > " + SixDigits(closed_m * 1e3) + " mm, dP > 0, Q != 0)");
    } else if (!options.samples && windows.empty()) {
      warnings->push_back(file + ": no steady window found (x and dP held for at least " +
                          SixDigits(options.windows.min_duration_s) + " s); fit every sample with --samples");
    }
  }
  return source;
}

}  // namespace

Expected<FlowPointSource> AppendFlowPoints(const Recording& recording, const FlowPointOptions& options,
                                           FlowPoints* points, std::vector<std::string>* warnings) {
  return AppendPoints(recording, nullptr, options, points, warnings);
}

Expected<FlowPointSource> AppendFlowPoints(Recording&& recording, const FlowPointOptions& options, FlowPoints* points,
                                           std::vector<std::string>* warnings) {
  return AppendPoints(recording, &recording, options, points, warnings);
}

}  // namespace valvemap
