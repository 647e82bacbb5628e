#include "orifice/displacement_flow.h"

#include <algorithm>
#include <cmath>
#include <sstream>

#include "signal/motion_margins.h"

namespace valvemap {
namespace {

std::string Number(double v) {
  std::ostringstream text;
  text.precision(3);
  text << v;
  return text.str();
}

// The flow of one recording, or its error. A position that does not move is not an error here
// (flow.no_motion says why); the caller decides.
Expected<DisplacementFlow> DisplacementFlowOf(Recording* recording, const DisplacementFlowOptions& options,
                                              std::vector<std::string>* warnings) {
  const std::string& file = recording->source;
  const Column* cylinder = recording->Find(Role::kCylinder);
  const auto t = recording->Values(Role::kTime);
  if (cylinder == nullptr || t.empty()) {
    return BadInput(file +
                    ": expected a cylinder position column (role cyl) and a time column "
                    "(role t) for the flow from displacement");
  }
  Expected<PistonAreas> areas = ResolvePistonAreas(*recording, options.areas);
  if (!areas) return std::unexpected(areas.error());
  const bool rod_port = options.port_side == CylinderSide::kRod;
  if (rod_port && !areas->rod_m2) {
    return BadInput(file +
                    ": no rod-side area for the flow at port B from displacement: give "
                    "--rod-area-m2 A or the metadata line '# rod_area_m2: A' (or '# rod "
                    "area: A UNIT', any area unit)");
  }
  DisplacementFlow flow;
  flow.file = file;
  flow.column = cylinder->header;
  flow.areas = *areas;
  flow.rows = recording->rows;
  const std::size_t source_field = cylinder->field;

  std::vector<double> q(recording->rows, 0.0);
  auto velocity = EstimateVelocity(t, cylinder->values, {options.velocity_window_s});
  if (!velocity) {
    const VelocityError& error = velocity.error();
    switch (error.kind) {
      case VelocityError::Kind::kTimeNotIncreasing:
        return BadInput(recording->CellLocation(error.sample, Role::kTime) + ": " + error.message);
      case VelocityError::Kind::kBadOptions:
        return UsageError(error.message);
      case VelocityError::Kind::kTooFewSamples:
        return BadInput(file + ": column '" + flow.column + "': " + error.message);
      case VelocityError::Kind::kNoMotion:
        flow.no_motion = file + ": column '" + flow.column + "': " + error.message;
        warnings->push_back(flow.no_motion + "; no flow from displacement in this file");
        break;
    }
  } else {
    const std::vector<double>& v = velocity->velocity_m_per_s;
    const MotionMargins margins = TrustedMotion(v, velocity->velocity_noise_m_per_s, velocity->half_window);
    for (std::size_t i = 0; i < q.size(); ++i) {
      if (!margins.keep[i]) continue;
      // The port's side when the edge is known; else the side that fills (the meter-in edge).
      const bool rod = options.port_side ? rod_port : v[i] < 0.0 && flow.areas.rod_m2;
      q[i] = (rod ? *flow.areas.rod_m2 : flow.areas.blank_m2) * v[i];
      ++(rod ? flow.rod_side : flow.blank_side);
      ++flow.kept;
    }
    flow.dropped_ends = margins.dropped_ends;
    flow.dropped_events = margins.dropped_events;
    flow.velocity = std::move(*velocity);
    flow.velocity.velocity_m_per_s.clear();
    if (flow.dropped_ends + flow.dropped_events > 0) {
      warnings->push_back(file + ": flow from displacement: dropped " +
                          std::to_string(flow.dropped_ends + flow.dropped_events) + " of " + std::to_string(flow.rows) +
                          " samples: " + std::to_string(flow.dropped_ends) + " within half a velocity window (" +
                          Number(0.5 * flow.velocity.window_s()) + " s) of the record's ends, " +
                          std::to_string(flow.dropped_events) + " still (|v| <= " + Number(kStillVelocitySigmas) +
                          " x the velocity noise) or within one window (" + Number(flow.velocity.window_s()) +
                          " s) of a stop, stroke end or reversal");
    }
  }

  // The meter, if any, is no longer the flow.
  for (Column& column : recording->columns) {
    if (column.role == Role::kFlow) column.role.reset();
  }
  Column derived;
  derived.name = kDisplacementFlowColumn;
  derived.unit_text = std::string(SiUnitName(Quantity::kFlow));
  derived.header = derived.name + " [" + derived.unit_text + "]";
  derived.unit = SiUnit(Quantity::kFlow);
  derived.role = Role::kFlow;
  derived.values = std::move(q);
  derived.field = source_field;  // messages about a flow sample point at its position reading
  recording->columns.push_back(std::move(derived));
  return flow;
}

}  // namespace

Expected<void> DisplacementFlowOptions::Validate() const {
  if (auto valid = areas.Validate(); !valid) return valid;
  if (velocity_window_s && !(std::isfinite(*velocity_window_s) && *velocity_window_s > 0.0)) {
    return UsageError("--velocity-window-s: expected a window > 0 s, got " + Number(*velocity_window_s));
  }
  return {};
}

std::string DisplacementFlow::side() const {
  if (blank_side > 0 && rod_side > 0) return "blank and rod";
  if (blank_side > 0) return "blank";
  if (rod_side > 0) return "rod";
  return "none";
}

double DisplacementFlow::largest_area_m2() const {
  if (rod_side == 0) return areas.blank_m2;
  return blank_side == 0 ? *areas.rod_m2 : std::max(areas.blank_m2, *areas.rod_m2);
}

double DisplacementFlow::flow_noise_m3_per_s() const { return largest_area_m2() * velocity.velocity_noise_m_per_s; }

Expected<std::vector<DisplacementFlow>> UseDisplacementFlow(std::vector<Recording>* recordings,
                                                            const DisplacementFlowOptions& options,
                                                            std::vector<std::string>* warnings) {
  if (auto valid = options.Validate(); !valid) return std::unexpected(valid.error());
  std::vector<DisplacementFlow> flows;
  std::vector<std::string> found;
  for (Recording& recording : *recordings) {
    Expected<DisplacementFlow> flow = DisplacementFlowOf(&recording, options, &found);
    if (!flow) return std::unexpected(flow.error());
    flows.push_back(std::move(*flow));
  }
  const bool any_moved =
      std::any_of(flows.begin(), flows.end(), [](const DisplacementFlow& f) { return f.no_motion.empty(); });
  if (!flows.empty() && !any_moved) return BadInput(flows.front().no_motion);
  warnings->insert(warnings->end(), found.begin(), found.end());
  return flows;
}

}  // namespace valvemap
