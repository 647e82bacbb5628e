#include "regress/fleet_summary.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <map>
#include <optional>

#include "base/number_text.h"

namespace valvemap::regress {
namespace {

// The margin described in the header; nullopt for a check without a scalar figure.
std::optional<double> Margin(const Check& check, const CheckOutcome& o) {
  const double m = o.measured;
  const auto one_sided = [](double distance, double bound) {
    return distance / (bound != 0.0 ? std::abs(bound) : 1.0);
  };
  switch (check.kind) {
    case ToleranceKind::kLimits:
      if (check.minimum && check.maximum) {
        const double width = *check.maximum - *check.minimum;
        return std::min(m - *check.minimum, *check.maximum - m) / (width > 0.0 ? width : 1.0);
      }
      return check.minimum ? one_sided(m - *check.minimum, *check.minimum)
                           : one_sided(*check.maximum - m, *check.maximum);
    case ToleranceKind::kMin:
      return one_sided(m - check.tolerance, check.tolerance);
    case ToleranceKind::kMax:
      return one_sided(check.tolerance - m, check.tolerance);
    case ToleranceKind::kRelative:
      return 1.0 - std::abs(m - check.expected) / std::max(check.tolerance * std::abs(check.expected), 1e-300);
    case ToleranceKind::kAbsolute:
      return 1.0 - std::abs(m - check.expected) / std::max(check.tolerance, 1e-300);
    case ToleranceKind::kSigma:
      return 1.0 - std::abs(m - check.expected) / std::max(check.tolerance * o.sigma, 1e-300);
    case ToleranceKind::kZoneIou:
      return one_sided(m - check.tolerance, check.tolerance);
    default:
      return std::nullopt;
  }
}

struct Sample {
  std::string name;
  double measured;
  double margin;
};

}  // namespace

FleetSummary SummarizeFleet(const RegressionResult& run) {
  FleetSummary summary;
  summary.cases = run.cases.size();
  std::vector<std::pair<std::string, std::string>> order;  // figure, unit
  std::map<std::string, std::vector<Sample>> samples;
  for (std::size_t i = 0; i < run.cases.size(); ++i) {
    const Case& c = *run.cases[i];
    const CaseResult& r = run.results[i];
    RejectedCase rejected{c.name, {}};
    if (!r.steps_ok) rejected.failing.push_back(r.message);
    for (std::size_t k = 0; k < r.outcomes.size(); ++k) {
      const Check& check = c.checks[k];
      const CheckOutcome& o = r.outcomes[k];
      if (!o.pass) {
        rejected.failing.push_back(o.message +
                                   (o.measured_available ? " (measured " + FormatMeasured(check, o) + ")" : ""));
      }
      const std::optional<double> margin = o.measured_available ? Margin(check, o) : std::nullopt;
      if (!margin) continue;
      if (!samples.contains(check.figure)) order.emplace_back(check.figure, check.unit);
      samples[check.figure].push_back({c.name, o.measured, *margin});
    }
    if (!rejected.failing.empty()) summary.rejected.push_back(std::move(rejected));
  }
  for (const auto& [figure, unit] : order) {
    std::vector<Sample>& s = samples[figure];
    FigureSummary f;
    f.figure = figure;
    f.unit = unit;
    f.cases = s.size();
    std::vector<double> values;
    for (const Sample& sample : s) values.push_back(sample.measured);
    std::sort(values.begin(), values.end());
    f.min = values.front();
    f.max = values.back();
    const std::size_t mid = values.size() / 2;
    f.median = values.size() % 2 ? values[mid] : 0.5 * (values[mid - 1] + values[mid]);
    std::stable_sort(s.begin(), s.end(), [](const Sample& a, const Sample& b) { return a.margin < b.margin; });
    for (std::size_t k = 0; k < std::min(kWorstCases, s.size()); ++k) f.worst.emplace_back(s[k].name, s[k].measured);
    summary.figures.push_back(std::move(f));
  }
  return summary;
}

std::string FleetSummaryText(const FleetSummary& summary) {
  using Row = std::array<std::string, 5>;
  std::vector<Row> rows{{"figure", "min", "median", "max", "worst " + std::to_string(kWorstCases)}};
  for (const FigureSummary& f : summary.figures) {
    std::string worst;
    for (const auto& [name, value] : f.worst)
      worst += (worst.empty() ? "" : ", ") + name + " " + WithUnit(value, f.unit);
    rows.push_back({f.figure, WithUnit(f.min, f.unit), WithUnit(f.median, f.unit), WithUnit(f.max, f.unit), worst});
  }
  std::array<std::size_t, 5> width{};
  for (const Row& row : rows) {
    for (std::size_t k = 0; k < row.size(); ++k) width[k] = std::max(width[k], row[k].size());
  }
  std::string text = "summary: " + std::to_string(summary.cases) + " cases, " +
                     std::to_string(summary.cases - summary.rejected.size()) + " accepted, " +
                     std::to_string(summary.rejected.size()) + " rejected\n";
  for (const Row& row : rows) {
    std::string line;
    for (std::size_t k = 0; k < row.size(); ++k) {
      line += row[k];
      if (k + 1 < row.size()) line += std::string(width[k] - row[k].size() + 2, ' ');
    }
    text += line + "\n";
  }
  for (const RejectedCase& r : summary.rejected) {
    text += "rejected " + r.name + ":";
    for (std::size_t k = 0; k < r.failing.size(); ++k) text += (k ? "; " : " ") + r.failing[k];
    text += "\n";
  }
  return text;
}

nlohmann::ordered_json FleetSummaryJson(const FleetSummary& summary) {
  using Json = nlohmann::ordered_json;
  Json figures = Json::array();
  for (const FigureSummary& f : summary.figures) {
    Json worst = Json::array();
    for (const auto& [name, value] : f.worst) worst.push_back({{"name", name}, {"measured", value}});
    figures.push_back({{"figure", f.figure},
                       {"unit", f.unit},
                       {"cases", f.cases},
                       {"min", f.min},
                       {"median", f.median},
                       {"max", f.max},
                       {"worst", std::move(worst)}});
  }
  Json rejected = Json::array();
  for (const RejectedCase& r : summary.rejected) rejected.push_back({{"name", r.name}, {"failing", r.failing}});
  return {{"cases", summary.cases},
          {"accepted", summary.cases - summary.rejected.size()},
          {"rejected_count", summary.rejected.size()},
          {"figures", std::move(figures)},
          {"rejected", std::move(rejected)}};
}

}  // namespace valvemap::regress
