#include "export/golden_vectors.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>
#include <sstream>
#include <vector>

#include "stage/lti_simulation.h"
#include "zone/zone_shape.h"

namespace valvemap {
namespace {

constexpr int kMapGrid = 12;              // 12 x 12 operating points for flow and inverse
constexpr int kZoneGrid = 16;             // 16 x 16 points over the zone's bounding box (+10 %)
constexpr double kZoneEdgeMargin = 1e-4;  // points this close to an edge (box-normalised) are skipped
constexpr int kSpoolPeriods = 400;

std::string G(double value) {
  char text[40];
  std::snprintf(text, sizeof text, "%.17g", value);
  return text;
}

// The root of eq 5.4 on [0, x_hi] by bisection in long double: the toolkit's reference inverse.
double ReferenceInverse(const ModifiedOrifice& model, double q, double dp, double x_hi) {
  long double lo = 0.0L, hi = x_hi;
  for (int i = 0; i < 200 && hi - lo > 0.0L; ++i) {
    const long double mid = 0.5L * (lo + hi);
    if (mid == lo || mid == hi) break;
    (ModifiedOrificeFlow(model.c, mid, static_cast<long double>(dp)) < q ? lo : hi) = mid;
  }
  return static_cast<double>(0.5L * (lo + hi));
}

// Distance of p from the nearest polygon edge, in coordinates scaled by the box size.
double EdgeDistance(const ExportZone& zone, double dp, double q, double dp_span, double q_span) {
  double best = std::numeric_limits<double>::infinity();
  const auto distance = [&](std::array<double, 2> a, std::array<double, 2> b) {
    const double ax = a[0] / dp_span, ay = a[1] / q_span, bx = b[0] / dp_span, by = b[1] / q_span;
    const double px = dp / dp_span, py = q / q_span;
    const double dx = bx - ax, dy = by - ay;
    const double length2 = dx * dx + dy * dy;
    const double t = length2 > 0 ? std::clamp(((px - ax) * dx + (py - ay) * dy) / length2, 0.0, 1.0) : 0.0;
    return std::hypot(px - ax - t * dx, py - ay - t * dy);
  };
  for (const auto& ring : zone.polygons) {
    for (std::size_t i = 0; i < ring.size(); ++i) best = std::min(best, distance(ring[i], ring[(i + 1) % ring.size()]));
  }
  if (zone.rectangle) {
    const auto& r = *zone.rectangle;
    const std::array<double, 2> corners[] = {{r[0], r[1]}, {r[2], r[1]}, {r[2], r[3]}, {r[0], r[3]}};
    for (int i = 0; i < 4; ++i) best = std::min(best, distance(corners[i], corners[(i + 1) % 4]));
  }
  return best;
}

void ZoneVectors(std::ostringstream& out, const ExportZone& zone) {
  if (zone.empty) {
    out << "zone " << G(1e6) << " " << G(1e-4) << " 0\n";
    return;
  }
  double dp_min = std::numeric_limits<double>::infinity(), dp_max = -dp_min, q_min = dp_min, q_max = -dp_min;
  const auto extend = [&](double dp, double q) {
    dp_min = std::min(dp_min, dp), dp_max = std::max(dp_max, dp);
    q_min = std::min(q_min, q), q_max = std::max(q_max, q);
  };
  for (const auto& ring : zone.polygons) {
    for (const auto& v : ring) extend(v[0], v[1]);
  }
  if (zone.rectangle)
    extend((*zone.rectangle)[0], (*zone.rectangle)[1]), extend((*zone.rectangle)[2], (*zone.rectangle)[3]);
  const double dp_span = dp_max - dp_min, q_span = q_max - q_min;
  for (int i = 0; i < kZoneGrid; ++i) {
    for (int j = 0; j < kZoneGrid; ++j) {
      const double dp = dp_min - 0.1 * dp_span + 1.2 * dp_span * (i + 0.5) / kZoneGrid;
      const double q = q_min - 0.1 * q_span + 1.2 * q_span * (j + 0.5) / kZoneGrid;
      if (EdgeDistance(zone, dp, q, dp_span, q_span) < kZoneEdgeMargin) continue;
      bool inside = false;
      if (!zone.polygons.empty()) {
        inside = PolygonsContain(zone.polygons, {dp, q});
      } else {
        const auto& r = *zone.rectangle;
        inside = dp >= r[0] && dp <= r[2] && q >= r[1] && q <= r[3];
      }
      out << "zone " << G(dp) << " " << G(q) << " " << (inside ? 1 : 0) << "\n";
    }
  }
}

// The spool controller over a command sequence (steps up, down, beyond the travel) with a
// measured spool lagging the reference, including a jump that saturates the output.
void SpoolVectors(std::ostringstream& out, const ControllerParameters& c, double command_limit_m) {
  std::vector<double> command(kSpoolPeriods);
  for (int k = 0; k < kSpoolPeriods; ++k) {
    command[static_cast<std::size_t>(k)] = k < 100 ? 1e-3 : k < 200 ? -0.5e-3 : k < 300 ? 2 * command_limit_m : 0.25e-3;
  }
  std::vector<double> limited = command;
  for (double& r : limited) r = std::clamp(r, -command_limit_m, command_limit_m);
  // The reference model from rest, by the toolkit's LTI simulation of the exported matrices.
  DiscreteSystem system;
  system.phi.resize(2, 2);
  system.phi << c.a[0][0], c.a[0][1], c.a[1][0], c.a[1][1];
  system.gamma_late = Eigen::Vector2d(c.b[0], c.b[1]);
  system.gamma_early = Eigen::Vector2d::Zero();
  system.c = Eigen::RowVector2d(c.c[0], c.c[1]);
  system.steady_state_per_input = Eigen::Vector2d::Zero();
  const std::vector<double> reference = SimulateResponse(system, limited);
  out << "spool reset\n";
  double integral = 0.0;
  for (int k = 0; k < kSpoolPeriods; ++k) {
    const std::size_t i = static_cast<std::size_t>(k);
    const double x_ref = reference[i];
    const double measured = (k == 50 ? 3.0 : 0.97) * (k > 0 ? reference[i - 1] : 0.0);
    const double error = x_ref - measured;
    const double u = c.proportional_V_per_m * error + integral;
    const double scale = std::abs(c.proportional_V_per_m) * (std::abs(x_ref) + std::abs(measured)) + std::abs(integral);
    if (!((u >= c.voltage_max_V && error > 0) || (u <= c.voltage_min_V && error < 0))) {
      integral = std::clamp(integral + c.integral_V_per_m_s * c.period_s * error, c.voltage_min_V, c.voltage_max_V);
    }
    out << "spool " << G(command[i]) << " " << G(measured) << " " << G(std::clamp(u, c.voltage_min_V, c.voltage_max_V))
        << " " << G(x_ref) << " " << G(scale) << " " << G(std::abs(x_ref) + std::abs(limited[i])) << "\n";
  }
}

// Flow and inverse records (`tag` "" or "meter_out_") on a 12 x 12 grid over the map's data
// domain, openings inside the runtime map's inverse range.
void MapVectors(std::ostringstream& out, const std::string& tag, const ModifiedOrifice& model,
                const vm_valve_map& map) {
  const OrificeDomain& d = model.domain;
  const double x_hi = map.spool_max_m;
  const double x_lo = std::min(d.x_min_m, x_hi);
  for (int i = 0; i < kMapGrid; ++i) {
    for (int j = 0; j < kMapGrid; ++j) {
      const double x = x_lo + (x_hi - x_lo) * (i + 0.5) / kMapGrid;
      const double dp = d.dp_min_Pa + (d.dp_max_Pa - d.dp_min_Pa) * (j + 0.5) / kMapGrid;
      const double q = model.Flow<double>(x, dp);
      out << tag << "flow " << G(x) << " " << G(dp) << " " << G(q) << "\n";
      out << tag << "inverse " << G(q) << " " << G(dp) << " " << G(ReferenceInverse(model, q, dp, x_hi)) << "\n";
    }
  }
}

}  // namespace

std::string GoldenVectorsText(const ModifiedOrifice& model, const ModifiedOrifice& meter_out,
                              const RuntimeParameters& parameters, const std::optional<ExportZone>& zone,
                              const std::optional<ControllerParameters>& controller, const nlohmann::json& provenance) {
  std::ostringstream out;
  out << "# valvemap golden vectors: " << provenance.value("tool", std::string()) << " "
      << provenance.value("version", std::string()) << ", " << provenance.value("date", std::string()) << "\n";
  for (const auto& input : provenance.value("inputs", nlohmann::json::array())) {
    out << "# input " << input.value("file", std::string()) << " sha256 " << input.value("sha256", std::string())
        << "\n";
  }
  out << "# format: lib/export/golden_vectors.h\n";
  MapVectors(out, "", model, parameters.map);
  MapVectors(out, "meter_out_", meter_out, parameters.metering.meter_out);
  if (zone) ZoneVectors(out, *zone);
  if (parameters.map_update && parameters.steady_flow) {
    const vm_map_update_config& u = *parameters.map_update;
    out << "map_update " << G(u.forgetting) << " " << G(u.bound) << " " << G(u.covariance_initial) << " "
        << G(u.covariance_max) << " " << G(u.common_drift) << " " << G(parameters.steady_flow->window_s) << " "
        << G(parameters.steady_flow->tolerance) << "\n";
  }
  if (controller && parameters.spool_controller) {
    SpoolVectors(out, *controller, parameters.spool_controller->command_limit_m);
  }
  return out.str();
}

}  // namespace valvemap
