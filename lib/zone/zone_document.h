// What `valvemap zone` delivers: the zone document (schema valvemap/zone/1), the summary table
// and the heat-map figure.
//
// zone.json, field by field (SI, units in the names):
//   "schema": "valvemap/zone/1"
//   "threshold_percent": 10            the %RSRE limit (eq 3.15)
//   "statistic": "mean" | "p95"        per-cell statistic compared with it
//   "min_count": 20                    cells with fewer samples are "no-data"
//   "axes": ["dp_Pa", "q_m3_per_s"] | ["x_m", "dp_Pa"]     order of every pair below
//   "bins": [{"axis": "dp_Pa", "scale": "log"|"linear", "edges": [...]}, {...}]
//   "empty": false                     true: no cell met the threshold; polygon, rectangle null
//   "polygons": [[[a, b], ...], ...]   outer boundaries of the zone's parts, largest first
//   "polygon": [[a, b], ...] | null    the largest part
//   "rectangle": {"min": [a, b], "max": [a, b]} | null    largest axis-aligned rectangle inside
//   (every %RSRE statistic is over per-sample values capped at 100 %, zone_analysis.h)
//   "cells": [{"index": [ix, iy], "min": [a, b], "max": [a, b], "count": n,
//              "mean_rsre_percent": m, "p95_rsre_percent": p, "state": "good"|"bad"|"no-data",
//              "in_zone": bool}, ...]  cells with at least one sample, row-major
//   "runs": [{"file", "min": [a, b], "max": [a, b], "samples", "mean_rsre_percent",
//             "p95_rsre_percent", "pass"}]            static runs, Fig. 3.22; min/max are
//                                                     the 1st/99th percentiles of the run
//                                                     (held-spool samples)
//   "dynamic": [{"file", "delay_s", "delay_at_search_limit", "correlation", "samples_in_zone",
//                "mean_rsre_percent", "std_rsre_percent", "pass"}]   (means absent: no sample)
//   "delay_s": median delay of the dynamic runs (absent without dynamic runs)
//   "provenance": {...}                added by the command (base/provenance.h)
#pragma once

#include <nlohmann/json.hpp>
#include <string>

#include "plot/heat_map.h"
#include "zone/zone_analysis.h"

namespace valvemap {

inline constexpr const char* kZoneKind = "zone";
inline constexpr int kZoneVersion = 1;

// The document above without provenance.
nlohmann::ordered_json ZoneDocument(const ZoneAnalysis& analysis);

// The human-readable summary (every number with its unit), several lines.
std::string ZoneTable(const ZoneAnalysis& analysis);

// "empty zone: no cell with at least K samples has mean %RSRE <= 10 % (best cell 23.4 %)".
std::string EmptyZoneMessage(const ZoneAnalysis& analysis);

// Heat map of the cells' mean %RSRE (colour bar 0 .. 2 x threshold), no-data cells hatched, the
// zone outline (orange), its largest rectangle (sky blue) and the static runs' rectangles (green
// pass, vermillion fail). Axes printed in MPa, L/min, mm.
plot::HeatMap ZoneHeatMap(const ZoneAnalysis& analysis);

}  // namespace valvemap
