#include "stage/primary_static_fit.h"

#include <algorithm>
#include <cmath>
#include <numeric>
#include <set>

#include "signal/parameter_covariance.h"
#include "signal/step_features.h"

namespace valvemap {
namespace {

// Hysteresis of one ramp record in % of its dP span: rising and falling samples binned by
// command, the largest difference of bin means.
Expected<double> RampHysteresis(const StageRecord& ramp) {
  constexpr int kBins = 10;  // wide bins: many samples per mean, so noise barely widens the loop
  const auto [v_low, v_high] = std::minmax_element(ramp.input.begin(), ramp.input.end());
  const auto [p_low, p_high] = std::minmax_element(ramp.output.begin(), ramp.output.end());
  const double width = (*v_high - *v_low) / kBins;
  if (!(width > 0.0) || !(*p_high > *p_low))
    return BadInput(ramp.name + ": the ramp has no command or pressure change");
  std::vector<double> sum[2] = {std::vector<double>(kBins, 0.0), std::vector<double>(kBins, 0.0)};
  std::vector<int> count[2] = {std::vector<int>(kBins, 0), std::vector<int>(kBins, 0)};
  for (std::size_t i = 1; i < ramp.input.size(); ++i) {
    const double dv = ramp.input[i] - ramp.input[i - 1];
    if (dv == 0.0) continue;
    const int branch = dv > 0.0 ? 0 : 1;
    const int bin = std::clamp(static_cast<int>((ramp.input[i] - *v_low) / width), 0, kBins - 1);
    sum[branch][static_cast<std::size_t>(bin)] += ramp.output[i];
    ++count[branch][static_cast<std::size_t>(bin)];
  }
  double gap = -1.0;
  for (std::size_t b = 0; b < kBins; ++b) {
    if (count[0][b] == 0 || count[1][b] == 0) continue;
    gap = std::max(gap, std::abs(sum[0][b] / count[0][b] - sum[1][b] / count[1][b]));
  }
  if (gap < 0.0) return BadInput(ramp.name + ": the ramp has no rising and falling branch over the same commands");
  return 100.0 * gap / (*p_high - *p_low);
}

}  // namespace

LineFit FitLine(std::span<const double> x, std::span<const double> y) {
  VALVEMAP_CHECK(x.size() == y.size() && x.size() >= 2);
  const double n = static_cast<double>(x.size());
  const double mx = std::accumulate(x.begin(), x.end(), 0.0) / n;
  const double my = std::accumulate(y.begin(), y.end(), 0.0) / n;
  double sxx = 0.0, sxy = 0.0, syy = 0.0;
  for (std::size_t i = 0; i < x.size(); ++i) {
    sxx += (x[i] - mx) * (x[i] - mx);
    sxy += (x[i] - mx) * (y[i] - my);
    syy += (y[i] - my) * (y[i] - my);
  }
  VALVEMAP_CHECK(sxx > 0.0);
  LineFit fit;
  fit.slope = sxy / sxx;
  fit.intercept = my - fit.slope * mx;
  const double sse = std::max(syy - fit.slope * sxy, 0.0);
  fit.r_squared = syy > 0.0 ? 1.0 - sse / syy : 1.0;
  if (x.size() > 2) {
    const double s2 = sse / (n - 2.0);
    fit.slope_se = std::sqrt(s2 / sxx);
    fit.intercept_se = std::sqrt(s2 * (1.0 / n + mx * mx / sxx));
  }
  return fit;
}

Expected<void> PrimaryStaticOptions::Validate() const {
  if (!(settled_fraction > 0.0 && settled_fraction <= 1.0)) return UsageError("settled fraction must be in (0, 1]");
  if (!(level_tolerance_V > 0.0)) return UsageError("level tolerance must be positive");
  if (!(saturation_tolerance > 0.0)) return UsageError("saturation tolerance must be positive");
  return {};
}

Expected<PrimaryStaticFit> FitPrimaryStatic(const std::vector<StageRecord>& staircases,
                                            const std::vector<StageRecord>& ramps,
                                            const PrimaryStaticOptions& options) {
  if (Expected<void> valid = options.Validate(); !valid) return std::unexpected(valid.error());
  PrimaryStaticFit fit;
  std::vector<double> supplies, gains;
  for (const StageRecord& record : staircases) {
    if (!record.supply_Pa)
      return BadInput(record.name + ": no supply pressure (a 'ps' column or '# supply pressure: ...' metadata)");
    StaticRun run;
    run.name = record.name;
    run.supply_Pa = *record.supply_Pa;
    for (const InputPlateau& plateau : FindInputPlateaus(record.input, options.level_tolerance_V, 4)) {
      const std::size_t length = plateau.end - plateau.begin;
      const std::size_t kept =
          std::max<std::size_t>(2, static_cast<std::size_t>(options.settled_fraction * static_cast<double>(length)));
      const std::span<const double> settled(record.output.data() + plateau.end - kept, kept);
      const double mean = std::accumulate(settled.begin(), settled.end(), 0.0) / static_cast<double>(kept);
      double squares = 0.0;
      for (double value : settled) squares += (value - mean) * (value - mean);
      run.levels.push_back({plateau.level, mean, std::sqrt(squares / static_cast<double>(kept - 1)), true});
    }
    std::set<double> voltages;
    for (const StaticLevel& level : run.levels)
      voltages.insert(std::round(level.voltage_V / options.level_tolerance_V));
    if (voltages.size() < 3) {
      return BadInput(record.name + ": a staircase needs at least 3 distinct held command levels, found " +
                      std::to_string(voltages.size()));
    }
    // Linear range: grow from the smallest |V| while each next level stays on the line.
    std::vector<std::size_t> order(run.levels.size());
    std::iota(order.begin(), order.end(), 0);
    std::stable_sort(order.begin(), order.end(), [&](std::size_t i, std::size_t j) {
      return std::abs(run.levels[i].voltage_V) < std::abs(run.levels[j].voltage_V);
    });
    std::vector<double> v, p;
    for (std::size_t k = 0; k < order.size(); ++k) {
      StaticLevel& level = run.levels[order[k]];
      std::set<double> distinct(v.begin(), v.end());
      if (distinct.size() >= 3) {
        const LineFit line = FitLine(v, p);
        const double predicted = line.slope * level.voltage_V + line.intercept;
        const double scale = std::abs(line.slope * level.voltage_V);
        if (std::abs(level.dp_Pa - predicted) > options.saturation_tolerance * scale) {
          for (std::size_t rest = k; rest < order.size(); ++rest) run.levels[order[rest]].in_linear_range = false;
          run.saturation_seen = true;
          break;
        }
      }
      v.push_back(level.voltage_V);
      p.push_back(level.dp_Pa);
      run.linear_range_V = std::max(run.linear_range_V, std::abs(level.voltage_V));
    }
    const LineFit line = FitLine(v, p);
    run.gain_Pa_per_V = std::abs(line.slope);  // the thesis makes slopes positive (Sec. 2.2.1.4)
    run.gain_se_Pa_per_V = line.slope_se;
    run.bias_Pa = line.intercept;
    run.r_squared = line.r_squared;
    supplies.push_back(run.supply_Pa);
    gains.push_back(run.gain_Pa_per_V);
    fit.runs.push_back(std::move(run));
  }
  const auto [low, high] = std::minmax_element(supplies.begin(), supplies.end());
  if (GainLawIdentifiability(supplies).identifiable) {
    const LineFit law = FitLine(supplies, gains);
    const double dof = static_cast<double>(supplies.size()) - 2.0;
    const double t = dof >= 1.0 ? StudentT975(dof) : 0.0;
    fit.gain_law.slope_per_V = law.slope;
    fit.gain_law.offset_Pa_per_V = law.intercept;
    fit.gain_law.slope_se_per_V = law.slope_se;
    fit.gain_law.offset_se_Pa_per_V = law.intercept_se;
    fit.gain_law.slope_half_width_95_per_V = t * law.slope_se;
    fit.gain_law.offset_half_width_95_Pa_per_V = t * law.intercept_se;
    fit.gain_law.dof = dof;
    fit.gain_law.r_squared = law.r_squared;
  } else {  // one setting: K_p there, the mean of the runs' gains (eq 2.17 at that Ps)
    const double n = static_cast<double>(gains.size());
    const double mean = std::accumulate(gains.begin(), gains.end(), 0.0) / n;
    double squares = 0.0;
    for (double g : gains) squares += (g - mean) * (g - mean);
    GainLaw& law = fit.gain_law;
    law.separable = false;
    law.supply_Pa = SupplySettings(supplies).front();
    law.gain_Pa_per_V = mean;
    // Several runs: their scatter, n - 1 dof; one run: its line's error, levels - 2 dof.
    law.gain_se_Pa_per_V = gains.size() > 1 ? std::sqrt(squares / (n - 1.0) / n) : fit.runs.front().gain_se_Pa_per_V;
    law.dof = gains.size() > 1
                  ? n - 1.0
                  : static_cast<double>(std::count_if(fit.runs.front().levels.begin(), fit.runs.front().levels.end(),
                                                      [](const StaticLevel& l) { return l.in_linear_range; })) -
                        2.0;
    law.gain_half_width_95_Pa_per_V = law.dof >= 1.0 ? StudentT975(law.dof) * law.gain_se_Pa_per_V : 0.0;
    law.note = NotSeparableText("staircase", law.supply_Pa, mean);
  }
  fit.model.slope_per_V = fit.gain_law.separable ? fit.gain_law.slope_per_V : 0.0;
  fit.model.offset_Pa_per_V = fit.gain_law.separable ? fit.gain_law.offset_Pa_per_V : fit.gain_law.gain_Pa_per_V;
  fit.model.linear_range_V = std::min_element(fit.runs.begin(), fit.runs.end(), [](const auto& a, const auto& b) {
                               return a.linear_range_V < b.linear_range_V;
                             })->linear_range_V;
  fit.model.supply_min_Pa = *low;
  fit.model.supply_max_Pa = *high;
  for (const StageRecord& ramp : ramps) {
    Expected<double> hysteresis = RampHysteresis(ramp);
    if (!hysteresis) return std::unexpected(hysteresis.error());
    fit.hysteresis_pct = std::max(fit.hysteresis_pct.value_or(0.0), *hysteresis);
  }
  Expected<SaturationEstimate> saturation = EstimateCommandSaturation(ramps);
  if (!saturation) return std::unexpected(saturation.error());
  fit.saturation = *saturation;
  return fit;
}

}  // namespace valvemap
