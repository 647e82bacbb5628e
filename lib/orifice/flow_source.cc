#include "orifice/flow_source.h"

#include <algorithm>
#include <cstdio>

namespace valvemap {
namespace {

constexpr double kLitrePerMinutePerCubicMetrePerSecond = 6e4;

// The value shared by every file, or null where they differ (or none has one).
nlohmann::ordered_json Shared(const std::vector<DisplacementFlow>& flows,
                              std::optional<double> (*get)(const DisplacementFlow&)) {
  const std::optional<double> first = get(flows.front());
  for (const DisplacementFlow& flow : flows) {
    if (get(flow) != first) return nullptr;
  }
  return first ? nlohmann::ordered_json(*first) : nlohmann::ordered_json(nullptr);
}

std::string SideUnion(const std::vector<DisplacementFlow>& flows) {
  bool blank = false, rod = false;
  for (const DisplacementFlow& flow : flows) {
    blank = blank || flow.blank_side > 0;
    rod = rod || flow.rod_side > 0;
  }
  return blank && rod ? "blank and rod" : blank ? "blank" : rod ? "rod" : "none";
}

nlohmann::ordered_json FileJson(const DisplacementFlow& flow) {
  const VelocityEstimate& v = flow.velocity;
  nlohmann::ordered_json file;
  file["file"] = flow.file;
  file["column"] = flow.column;
  file["area_m2"] = flow.areas.blank_m2;
  file["area_from"] = flow.areas.blank_from;
  file["rod_area_m2"] = flow.areas.rod_m2 ? nlohmann::ordered_json(*flow.areas.rod_m2) : nullptr;
  file["rod_area_from"] = flow.areas.rod_from;
  file["side"] = flow.side();
  file["window_s"] = flow.no_motion.empty() ? v.window_s() : 0.0;
  file["window_samples"] = flow.no_motion.empty() ? v.window_samples() : 0;
  file["window_automatic"] = v.automatic;
  file["position_noise_m"] = v.position_noise_m;
  file["velocity_noise_m_per_s"] = v.velocity_noise_m_per_s;
  file["velocity_bias_m_per_s"] = v.velocity_bias_m_per_s;
  file["flow_noise_m3_per_s"] = flow.flow_noise_m3_per_s();
  file["lag_s"] = v.lag_s;
  file["rows"] = flow.rows;
  file["kept"] = flow.kept;
  file["dropped_ends"] = flow.dropped_ends;
  file["dropped_events"] = flow.dropped_events;
  file["moved"] = flow.no_motion.empty();
  return file;
}

}  // namespace

nlohmann::ordered_json FlowSourceJson(const std::vector<DisplacementFlow>& flows) {
  nlohmann::ordered_json source;
  if (flows.empty()) {
    source["kind"] = "meter";
    return source;
  }
  double window_s = 0.0, lag_s = 0.0, noise = 0.0;
  nlohmann::ordered_json files = nlohmann::ordered_json::array();
  for (const DisplacementFlow& flow : flows) {
    if (flow.no_motion.empty()) window_s = std::max(window_s, flow.velocity.window_s());
    lag_s = std::max(lag_s, flow.velocity.lag_s);
    noise = std::max(noise, flow.flow_noise_m3_per_s());
    files.push_back(FileJson(flow));
  }
  source["kind"] = "displacement";
  source["column"] = flows.front().column;
  source["area_m2"] = Shared(flows, [](const DisplacementFlow& f) { return std::optional<double>(f.areas.blank_m2); });
  source["rod_area_m2"] = Shared(flows, [](const DisplacementFlow& f) { return f.areas.rod_m2; });
  source["side"] = SideUnion(flows);
  source["window_s"] = window_s;
  source["lag_s"] = lag_s;
  source["flow_noise_m3_per_s"] = noise;
  source["files"] = files;
  return source;
}

std::string FlowSourceTable(const std::vector<DisplacementFlow>& flows) {
  if (flows.empty()) return "";
  std::string table = "Flow from displacement (piston area x centred least-squares velocity):\n";
  char line[512];
  for (const DisplacementFlow& flow : flows) {
    if (!flow.no_motion.empty()) {
      std::snprintf(line, sizeof line, "  %s: %s did not move: no flow\n", flow.file.c_str(), flow.column.c_str());
      table += line;
      continue;
    }
    const VelocityEstimate& v = flow.velocity;
    std::string area;
    if (flow.rod_side == 0 || flow.blank_side > 0) {
      std::snprintf(line, sizeof line, "blank side %.6g mm^2 (%s)", flow.areas.blank_m2 * 1e6,
                    flow.areas.blank_from.c_str());
      area = line;
    }
    if (flow.rod_side > 0) {
      std::snprintf(line, sizeof line, "%srod side %.6g mm^2 (%s)%s", area.empty() ? "" : ", ",
                    *flow.areas.rod_m2 * 1e6, flow.areas.rod_from.c_str(), area.empty() ? "" : " while retracting");
      area += line;
    }
    std::snprintf(line, sizeof line,
                  "  %s: %s, %s; window %.4g s (%d samples, %s), LVDT noise %.3g um, flow noise "
                  "%.3g L/min, curvature bias %.3g L/min, lag %.3g s; %zu of %zu samples kept\n",
                  flow.file.c_str(), flow.column.c_str(), area.c_str(), v.window_s(), v.window_samples(),
                  v.automatic ? "chosen from the data" : "--velocity-window-s", v.position_noise_m * 1e6,
                  flow.flow_noise_m3_per_s() * kLitrePerMinutePerCubicMetrePerSecond,
                  flow.largest_area_m2() * v.velocity_bias_m_per_s * kLitrePerMinutePerCubicMetrePerSecond, v.lag_s,
                  flow.kept, flow.rows);
    table += line;
  }
  return table;
}

}  // namespace valvemap
