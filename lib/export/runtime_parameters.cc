#include "export/runtime_parameters.h"

#include <cmath>

#include "base/json_document.h"
#include "design/thesis_controller.h"
#include "export/reference_model_lag.h"

namespace valvemap {
namespace {

// Grid on which the monotone branch is searched, then refined by bisection.
constexpr int kMonotoneGrid = 4096;

// dQ/dx / sqrt(dP) of eq 3.8 at (x, dP).
double FlowSlope(const ModifiedOrifice& model, double x, double dp) {
  const auto& c = model.c;
  const double e_slope = std::exp(c[2] * x), e_intercept = std::exp(c[5] * x);
  const double m = c[0] + c[1] * e_slope, dm = c[1] * c[2] * e_slope;
  const double b = c[3] + c[4] * e_intercept, db = c[4] * c[5] * e_intercept;
  return (m + x * dm) * dp + (b + x * db);
}

bool Rising(const ModifiedOrifice& model, double x) {
  return FlowSlope(model, x, model.domain.dp_min_Pa) > 0 && FlowSlope(model, x, model.domain.dp_max_Pa) > 0;
}

Expected<std::array<double, 2>> Point(const std::string& path, const std::string& field,
                                      const nlohmann::ordered_json& node) {
  if (!node.is_array() || node.size() != 2 || !node[0].is_number() || !node[1].is_number() ||
      !std::isfinite(node[0].get<double>()) || !std::isfinite(node[1].get<double>())) {
    return BadInput(path + ": " + field + ": expected a pair of finite numbers [dp_Pa, q_m3_per_s]");
  }
  return std::array<double, 2>{node[0].get<double>(), node[1].get<double>()};
}

vm_real Real(double value) { return static_cast<vm_real>(value); }

}  // namespace

Expected<ExportZone> ReadExportZone(const std::string& path) {
  Expected<nlohmann::ordered_json> document = ReadDocument(path, "zone", 1);
  if (!document) return std::unexpected(document.error());
  return ExportZoneFromDocument(*document, path);
}

Expected<ExportZone> ExportZoneFromDocument(const nlohmann::ordered_json& d, const std::string& path) {
  if (!d.contains("axes") || d["axes"] != nlohmann::ordered_json::array({"dp_Pa", "q_m3_per_s"})) {
    return BadInput(path +
                    ": axes: expected [\"dp_Pa\", \"q_m3_per_s\"] (the runtime checks (dP, Q); "
                    "make the zone with --axes dp,q)");
  }
  if (!d.contains("empty") || !d["empty"].is_boolean()) return BadInput(path + ": empty: expected true or false");
  ExportZone zone;
  zone.empty = d["empty"].get<bool>();
  if (zone.empty) return zone;
  // "polygons" (all parts) when present, else the single "polygon".
  nlohmann::ordered_json rings = nlohmann::ordered_json::array();
  if (d.contains("polygons") && d["polygons"].is_array()) {
    rings = d["polygons"];
  } else if (d.contains("polygon") && d["polygon"].is_array()) {
    rings.push_back(d["polygon"]);
  }
  std::size_t vertices = 0;
  for (std::size_t i = 0; i < rings.size(); ++i) {
    const std::string field = "polygons/" + std::to_string(i);
    if (!rings[i].is_array() || rings[i].size() < 3) {
      return BadInput(path + ": " + field + ": expected a polygon of at least 3 vertices");
    }
    std::vector<std::array<double, 2>> ring;
    for (std::size_t j = 0; j < rings[i].size(); ++j) {
      Expected<std::array<double, 2>> p = Point(path, field + "/" + std::to_string(j), rings[i][j]);
      if (!p) return std::unexpected(p.error());
      ring.push_back(*p);
    }
    vertices += ring.size();
    zone.polygons.push_back(std::move(ring));
  }
  if (zone.polygons.size() > VM_ZONE_MAX_RINGS || vertices > VM_ZONE_MAX_VERTICES) {
    return BadInput(path + ": polygons: expected at most " + std::to_string(VM_ZONE_MAX_RINGS) + " polygons and " +
                    std::to_string(VM_ZONE_MAX_VERTICES) + " vertices (runtime limits), found " +
                    std::to_string(zone.polygons.size()) + " and " + std::to_string(vertices));
  }
  if (d.contains("rectangle") && !d["rectangle"].is_null()) {
    const auto& r = d["rectangle"];
    if (!r.is_object() || !r.contains("min") || !r.contains("max")) {
      return BadInput(path + ": rectangle: expected {\"min\": [dp_Pa, q_m3_per_s], \"max\": [...]}");
    }
    Expected<std::array<double, 2>> lo = Point(path, "rectangle/min", r["min"]);
    if (!lo) return std::unexpected(lo.error());
    Expected<std::array<double, 2>> hi = Point(path, "rectangle/max", r["max"]);
    if (!hi) return std::unexpected(hi.error());
    zone.rectangle = std::array<double, 4>{(*lo)[0], (*lo)[1], (*hi)[0], (*hi)[1]};
  }
  if (zone.polygons.empty() && !zone.rectangle) {
    return BadInput(path + ": expected polygons or a rectangle in a zone that is not empty");
  }
  return zone;
}

namespace {

// The boundary between x_rising (where Rising holds) and x_falling, by bisection.
double RisingBoundary(const ModifiedOrifice& model, double x_rising, double x_falling) {
  for (int k = 0; k < 100 && std::abs(x_falling - x_rising) > 1e-15 * model.domain.x_max_m; ++k) {
    const double mid = 0.5 * (x_rising + x_falling);
    (Rising(model, mid) ? x_rising : x_falling) = mid;
  }
  return x_rising;
}

}  // namespace

std::array<double, 2> MonotoneSpoolRange(const ModifiedOrifice& model) {
  const double x_max = model.domain.x_max_m;
  const double x_min = std::max(0.0, model.domain.x_min_m);
  auto grid = [&](int i) { return x_max * i / kMonotoneGrid; };
  // Maximal runs of rising grid points; keep the one that covers most of the data's openings.
  std::array<double, 2> best{0.0, 0.0};
  double best_overlap = -1.0;
  for (int i = 0; i <= kMonotoneGrid;) {
    if (!Rising(model, grid(i))) {
      ++i;
      continue;
    }
    int j = i;
    while (j < kMonotoneGrid && Rising(model, grid(j + 1))) ++j;
    const double lo = i == 0 ? 0.0 : RisingBoundary(model, grid(i), grid(i - 1));
    const double hi = j == kMonotoneGrid ? x_max : RisingBoundary(model, grid(j), grid(j + 1));
    const double overlap = std::min(hi, x_max) - std::max(lo, x_min);
    if (overlap > best_overlap) {
      best_overlap = overlap;
      best = {lo, hi};
    }
    i = j + 1;
  }
  return best;
}

namespace {

// The runtime map of `model`: coefficients, the monotone opening range, the data domain.
Expected<vm_valve_map> RuntimeMap(const ModifiedOrifice& model, const std::string& what) {
  const OrificeDomain& d = model.domain;
  if (!(d.x_max_m > 0.0) || !(d.dp_max_Pa > 0.0)) {
    return BadInput(what + " domain: expected x_max_m > 0 and dp_max_Pa > 0 for the runtime map");
  }
  vm_valve_map map{};
  for (int i = 0; i < 6; ++i) map.c[i] = Real(model.c[static_cast<std::size_t>(i)]);
  const auto [lower, limit] = MonotoneSpoolRange(model);
  if (!(limit > lower)) return BadInput(what + ": the flow does not rise with the opening anywhere in the domain");
  map.spool_min_m = Real(lower);
  map.spool_max_m = Real(limit);
  map.domain = {Real(d.x_min_m),   Real(d.x_max_m),        Real(d.dp_min_Pa),
                Real(d.dp_max_Pa), Real(d.q_min_m3_per_s), Real(d.q_max_m3_per_s)};
  return map;
}

}  // namespace

Expected<void> SetMeterOutMap(const ModifiedOrifice& meter_out, RuntimeParameters* parameters) {
  Expected<vm_valve_map> map = RuntimeMap(meter_out, "meter-out model");
  if (!map) return std::unexpected(map.error());
  parameters->metering.meter_out = *map;
  return {};
}

vm_zone RuntimeZone(const ExportZone& zone) {
  vm_zone z{};
  z.empty = zone.empty ? 1 : 0;
  int32_t next = 0;
  for (const auto& ring : zone.polygons) {
    z.ring_start[z.ring_total] = next;
    z.ring_count[z.ring_total] = static_cast<int32_t>(ring.size());
    for (const auto& vertex : ring) {
      z.dp_Pa[next] = Real(vertex[0]);
      z.q_m3_per_s[next] = Real(vertex[1]);
      ++next;
    }
    ++z.ring_total;
  }
  if (zone.rectangle) {
    z.rect_dp_min_Pa = Real((*zone.rectangle)[0]);
    z.rect_q_min_m3_per_s = Real((*zone.rectangle)[1]);
    z.rect_dp_max_Pa = Real((*zone.rectangle)[2]);
    z.rect_q_max_m3_per_s = Real((*zone.rectangle)[3]);
  }
  return z;
}

void SetMeterOutZone(const ExportZone& zone, RuntimeParameters* parameters) {
  parameters->zone_meter_out = RuntimeZone(zone);
}

Expected<RuntimeParameters> MakeRuntimeParameters(const ModifiedOrifice& model, const std::optional<ExportZone>& zone,
                                                  const std::optional<ControllerParameters>& controller,
                                                  double meter_out_bias_m) {
  const OrificeDomain& d = model.domain;
  Expected<vm_valve_map> map = RuntimeMap(model, "model");
  if (!map) return std::unexpected(map.error());
  if (!(std::isfinite(meter_out_bias_m) && meter_out_bias_m >= 0.0)) {
    return BadInput("--meter-out-bias: expected a non-negative opening in m");
  }
  RuntimeParameters p;
  p.map = *map;
  const double lower = p.map.spool_min_m, limit = p.map.spool_max_m;
  p.monotone_branch_cut = lower > 0.0 || limit < d.x_max_m;
  p.metering.meter_in = p.map;
  p.metering.meter_out = p.map;
  p.metering.meter_out_bias_m = Real(meter_out_bias_m);
  // K is largest at x = 0 for decaying exponentials; the grid covers any sign of C3, C6.
  double k_max = 0.0;
  for (int i = 0; i <= kMonotoneGrid; ++i) {
    const double x = lower + (limit - lower) * i / kMonotoneGrid;
    for (double dp : {d.dp_min_Pa, d.dp_max_Pa}) {
      const auto& c = model.c;
      k_max = std::max(k_max, (c[0] + c[1] * std::exp(c[2] * x)) * dp + c[3] + c[4] * std::exp(c[5] * x));
    }
  }
  const double period = controller ? controller->period_s : thesis::kControlPeriod_s;
  p.first_order = {Real(1.0 / (period * k_max)), Real(period)};
  if (zone) p.zone = RuntimeZone(*zone);
  if (controller) {
    vm_spool_controller s{};
    for (int i = 0; i < 2; ++i) {
      for (int j = 0; j < 2; ++j) s.a[i][j] = Real(controller->a[i][j]);
      s.b[i] = Real(controller->b[i]);
      s.c[i] = Real(controller->c[i]);
    }
    s.proportional_V_per_m = Real(controller->proportional_V_per_m);
    s.integral_V_per_m_s = Real(controller->integral_V_per_m_s);
    s.period_s = Real(controller->period_s);
    s.voltage_min_V = Real(controller->voltage_min_V);
    s.voltage_max_V = Real(controller->voltage_max_V);
    s.command_limit_m = Real(limit);
    p.spool_controller = s;
    p.preview_s = ReferenceModelLag_s(s);
  }
  return p;
}

vm_arm RuntimeArm(const ArmDocument& a) {
  vm_arm arm{};
  arm.l_bc_m = a.l_bc_m;
  arm.l_ac_m = a.l_ac_m;
  arm.theta_offset_rad = a.angle_offset_rad;
  arm.theta_min_rad = a.theta_min_rad;
  arm.theta_max_rad = a.theta_max_rad;
  arm.piston_area_m2 = a.piston_area_m2;
  return arm;
}

std::array<double, 14> ValveMapValues(const vm_valve_map& map) {
  return {map.c[0],
          map.c[1],
          map.c[2],
          map.c[3],
          map.c[4],
          map.c[5],
          map.spool_min_m,
          map.spool_max_m,
          map.domain.x_min_m,
          map.domain.x_max_m,
          map.domain.dp_min_Pa,
          map.domain.dp_max_Pa,
          map.domain.q_min_m3_per_s,
          map.domain.q_max_m3_per_s};
}

}  // namespace valvemap
