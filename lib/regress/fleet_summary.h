// `valvemap regress --summary`: the fleet's view of a run (one run or merged shards): per
// figure the distribution over the cases that measured it (min, median, max) and the worst
// cases by name, then the rejected cases with their failing figures (docs/fleet.md).
//
// "Worst" is the smallest margin: the distance to the nearest limit as a fraction of the
// allowed range, negative beyond it:
//   limits a .. b: min(m - a, b - m) / (b - a); only min a: (m - a) / |a|; only max b: (b - m) / |b|
//   min / max bounds as the one-sided limits; rel, abs, sigma: 1 - |m - e| / allowed deviation;
//   iou_min: (IoU - bound) / bound. Poles and digests have no scalar and are left out.
#pragma once

#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "regress/regression.h"

namespace valvemap::regress {

// How many worst cases a figure lists.
inline constexpr std::size_t kWorstCases = 5;

struct FigureSummary {
  std::string figure;
  std::string unit;
  std::size_t cases = 0;                              // cases that measured it
  double min = 0.0, median = 0.0, max = 0.0;          // in `unit`; median of an even count: mean of the middle two
  std::vector<std::pair<std::string, double>> worst;  // (case, measured), smallest margin first
};

struct RejectedCase {
  std::string name;
  std::vector<std::string> failing;  // `figure "damping": below the acceptance limit 14500 N s/m (measured
                                     // 11232.1 N s/m)`, or the steps' failure
};

struct FleetSummary {
  std::size_t cases = 0;
  std::vector<FigureSummary> figures;  // in order of first appearance in the manifest
  std::vector<RejectedCase> rejected;  // in manifest order
};

FleetSummary SummarizeFleet(const RegressionResult& run);

// The summary as the command prints it, and as the document's "summary" object:
//   {"cases", "accepted", "rejected_count", "figures": [{"figure", "unit", "cases", "min", "median", "max",
//    "worst": [{"name", "measured"}]}], "rejected": [{"name", "failing": [...]}]}
std::string FleetSummaryText(const FleetSummary& summary);
nlohmann::ordered_json FleetSummaryJson(const FleetSummary& summary);

}  // namespace valvemap::regress
