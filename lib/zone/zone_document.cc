#include "zone/zone_document.h"

#include <cmath>
#include <sstream>

#include "base/json_document.h"
#include "base/number_text.h"

namespace valvemap {
namespace {

using Json = nlohmann::ordered_json;

// Printed units of the axes (SI inside): MPa, L/min, mm.
constexpr double kMegapascalPerPascal = 1e-6;
constexpr double kLitrePerMinutePerCubicMetrePerSecond = 60000.0;
constexpr double kMillimetrePerMetre = 1e3;

struct AxisNames {
  std::string field;   // JSON, "dp_Pa"
  plot::Axis printed;  // figure axis
};

AxisNames PressureAxis() { return {"dp_Pa", plot::Axis{"pressure drop dp", "MPa", kMegapascalPerPascal}}; }
AxisNames FlowAxis() { return {"q_m3_per_s", plot::Axis{"flow q", "L/min", kLitrePerMinutePerCubicMetrePerSecond}}; }
AxisNames SpoolAxis() { return {"x_m", plot::Axis{"spool x", "mm", kMillimetrePerMetre}}; }

std::array<AxisNames, 2> ZoneAxisNames(ZoneAxes axes) {
  if (axes == ZoneAxes::kPressureFlow) return {PressureAxis(), FlowAxis()};
  return {SpoolAxis(), PressureAxis()};
}

Json Pair(const std::array<double, 2>& value) { return Json::array({value[0], value[1]}); }

Json PolygonJson(const ZonePolygon& polygon) {
  Json points = Json::array();
  for (const auto& point : polygon) points.push_back(Pair(point));
  return points;
}

// "3.5 MPa" style printing of a pair's component in its printed unit.
std::string Printed(const plot::Axis& axis, double si) {
  return SignificantDigits(si * axis.unit_per_si, 4) + " " + axis.unit;
}

std::string RangeText(const std::array<AxisNames, 2>& names, const std::array<double, 2>& min,
                      const std::array<double, 2>& max) {
  return names[0].printed.name + " " + Printed(names[0].printed, min[0]) + " .. " + Printed(names[0].printed, max[0]) +
         ", " + names[1].printed.name + " " + Printed(names[1].printed, min[1]) + " .. " +
         Printed(names[1].printed, max[1]);
}

}  // namespace

Json ZoneDocument(const ZoneAnalysis& analysis) {
  const ZoneOptions& options = analysis.options;
  const ZoneMap& map = analysis.map;
  const auto names = ZoneAxisNames(options.axes);
  Json document;
  document["schema"] = SchemaName(kZoneKind, kZoneVersion);
  document["threshold_percent"] = options.threshold_percent;
  document["statistic"] = ToString(options.statistic);
  document["min_count"] = options.min_count;
  document["axes"] = Json::array({names[0].field, names[1].field});
  Json bins = Json::array();
  const std::array<const BinAxis*, 2> axes{&map.x, &map.y};
  for (int k = 0; k < 2; ++k) {
    bins.push_back(Json{{"axis", names[k].field},
                        {"scale", axes[k]->scale == BinScale::kLog ? "log" : "linear"},
                        {"edges", axes[k]->edges}});
  }
  document["bins"] = bins;
  document["empty"] = map.empty();
  Json polygons = Json::array();
  for (const ZonePolygon& polygon : map.polygons) polygons.push_back(PolygonJson(polygon));
  document["polygons"] = polygons;
  document["polygon"] = map.empty() ? Json(nullptr) : PolygonJson(map.polygons.front());
  document["rectangle"] =
      map.rectangle ? Json{{"min", Pair(map.rectangle->min)}, {"max", Pair(map.rectangle->max)}} : Json(nullptr);
  Json cells = Json::array();
  for (int iy = 0; iy < map.y.cells(); ++iy) {
    for (int ix = 0; ix < map.x.cells(); ++ix) {
      const ZoneCell& cell = map.cell(ix, iy);
      if (cell.count == 0) continue;
      cells.push_back(Json{{"index", Json::array({ix, iy})},
                           {"min", Json::array({map.x.edges[ix], map.y.edges[iy]})},
                           {"max", Json::array({map.x.edges[ix + 1], map.y.edges[iy + 1]})},
                           {"count", cell.count},
                           {"mean_rsre_percent", cell.mean_percent},
                           {"p95_rsre_percent", cell.p95_percent},
                           {"state", ToString(cell.state)},
                           {"in_zone", cell.in_zone}});
    }
  }
  document["cells"] = cells;
  Json runs = Json::array();
  for (const RunCheck& run : analysis.runs) {
    runs.push_back(Json{{"file", run.source},
                        {"min", Pair(run.min)},
                        {"max", Pair(run.max)},
                        {"samples", run.samples},
                        {"mean_rsre_percent", run.mean_percent},
                        {"p95_rsre_percent", run.p95_percent},
                        {"pass", run.pass}});
  }
  document["runs"] = runs;
  Json dynamic = Json::array();
  for (const DynamicCheck& check : analysis.dynamic) {
    Json entry{{"file", check.source},
               {"delay_s", check.delay.delay_s},
               {"delay_at_search_limit", check.delay.at_search_limit},
               {"correlation", check.delay.correlation},
               {"samples_in_zone", check.samples_in_zone}};
    if (check.mean_percent) entry["mean_rsre_percent"] = *check.mean_percent;
    if (check.std_percent) entry["std_rsre_percent"] = *check.std_percent;
    entry["pass"] = check.pass;
    dynamic.push_back(entry);
  }
  document["dynamic"] = dynamic;
  if (const auto delay = analysis.MedianDelay()) document["delay_s"] = *delay;
  return document;
}

std::string EmptyZoneMessage(const ZoneAnalysis& analysis) {
  const ZoneOptions& options = analysis.options;
  std::string message = "empty zone: no cell with at least " + std::to_string(options.min_count) + " samples has " +
                        ToString(options.statistic) + " %RSRE <= " + SixDigits(options.threshold_percent) + " %";
  if (const auto best = analysis.map.BestStatistic(options.statistic)) {
    message += " (best cell " + SignificantDigits(*best, 3) + " %)";
  } else {
    message += " (no cell has enough samples: lower --min-count or coarsen --grid)";
  }
  return message;
}

std::string ZoneTable(const ZoneAnalysis& analysis) {
  const ZoneOptions& options = analysis.options;
  const ZoneMap& map = analysis.map;
  const auto names = ZoneAxisNames(options.axes);
  std::ostringstream out;
  std::size_t in_zone = 0;
  std::size_t no_data = 0;
  for (const ZoneCell& cell : map.cells) {
    in_zone += cell.in_zone;
    no_data += cell.state == CellState::kNoData;
  }
  out << "zone of confidence: " << ToString(options.statistic) << " %RSRE <= " << SixDigits(options.threshold_percent)
      << " % on " << ToString(options.axes) << ", " << map.x.cells() << " x " << map.y.cells() << " cells ("
      << (map.x.scale == BinScale::kLog ? "log" : "linear") << " x "
      << (map.y.scale == BinScale::kLog ? "log" : "linear") << "), " << map.samples << " samples\n";
  out << "  cells in zone: " << in_zone << ", no data (< " << options.min_count << " samples): " << no_data << "\n";
  if (map.empty()) {
    out << "  " << EmptyZoneMessage(analysis) << "\n";
  } else {
    out << "  parts: " << map.polygons.size() << ", largest polygon: " << map.polygons.front().size() << " vertices\n";
    out << "  largest rectangle: " << RangeText(names, map.rectangle->min, map.rectangle->max) << "\n";
  }
  for (const RunCheck& run : analysis.runs) {
    out << "  run " << run.source << ": " << RangeText(names, run.min, run.max) << ", mean "
        << SignificantDigits(run.mean_percent, 3) << " %, p95 " << SignificantDigits(run.p95_percent, 3)
        << " %: " << (run.pass ? "pass" : "fail") << "\n";
  }
  for (const DynamicCheck& check : analysis.dynamic) {
    out << "  dynamic " << check.source << ": delay " << SignificantDigits(check.delay.delay_s, 4) << " s"
        << (check.delay.at_search_limit ? " (at the search limit)" : "") << ", " << check.samples_in_zone
        << " samples in the zone";
    if (check.mean_percent) {
      out << ", mean " << SignificantDigits(*check.mean_percent, 3) << " %";
      if (check.std_percent) out << " +- " << SignificantDigits(*check.std_percent, 3) << " %";
      out << ": " << (check.pass ? "pass" : "fail");
    }
    out << "\n";
  }
  return out.str();
}

plot::HeatMap ZoneHeatMap(const ZoneAnalysis& analysis) {
  const ZoneOptions& options = analysis.options;
  const ZoneMap& map = analysis.map;
  const auto names = ZoneAxisNames(options.axes);
  plot::HeatMap heat;
  heat.title =
      "Zone of confidence: mean %RSRE per cell (eq 3.15), zone <= " + SixDigits(options.threshold_percent) + " %";
  heat.x_axis = names[0].printed;
  heat.y_axis = names[1].printed;
  heat.x_axis.scale = map.x.scale == BinScale::kLog ? plot::AxisScale::kLog : plot::AxisScale::kLinear;
  heat.y_axis.scale = map.y.scale == BinScale::kLog ? plot::AxisScale::kLog : plot::AxisScale::kLinear;
  heat.color_axis = plot::Axis{"mean %RSRE", "%"};
  heat.x_edges = map.x.edges;
  heat.y_edges = map.y.edges;
  heat.color_max = 2.0 * options.threshold_percent;
  for (const ZoneCell& cell : map.cells) {
    heat.values.push_back(cell.state == CellState::kNoData ? NAN : cell.mean_percent);
  }
  const auto rectangle = [](const std::array<double, 2>& min, const std::array<double, 2>& max) {
    return std::vector<std::array<double, 2>>{{min[0], min[1]}, {max[0], min[1]}, {max[0], max[1]}, {min[0], max[1]}};
  };
  for (const RunCheck& run : analysis.runs) {
    heat.overlays.push_back(plot::Overlay{rectangle(run.min, run.max), run.pass ? plot::kGreen : plot::kVermillion, 1,
                                          true, run.pass ? "run: pass" : "run: fail"});
  }
  for (const ZonePolygon& polygon : map.polygons) {
    heat.overlays.push_back(plot::Overlay{polygon, plot::kOrange, 3, true, "zone"});
  }
  if (map.rectangle) {
    heat.overlays.push_back(
        plot::Overlay{rectangle(map.rectangle->min, map.rectangle->max), plot::kSkyBlue, 2, true, "largest rectangle"});
  }
  return heat;
}

}  // namespace valvemap
