#include "proof/lffc_run.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <numbers>

#include "design/thesis_controller.h"
#include "proof/angular_velocity.h"
#include "proof/loop_parameters.h"
#include "sim/rig_simulator.h"

namespace valvemap::proof {
namespace {

// Varying supply (Sec. 5.5.3): the thesis turned the relief valve by hand (Fig. 5.25); here a
// triangle between the matrix's lowest and highest supplies, one cycle about every T_traj of
// the 0.2 rad/s case.
constexpr double kVaryingSupplyLow_Pa = thesis::kConstantVelocitySupplies_Pa[0];
constexpr double kVaryingSupplyHigh_Pa = thesis::kConstantVelocitySupplies_Pa[3];
constexpr double kVaryingSupplyPeriod_s = 4.0;

template <typename... Values>
std::string Format(const char* format, Values... values) {
  char text[64];
  std::snprintf(text, sizeof text, format, values...);
  return text;
}

// Triangle wave of period T starting at +1 (t = 0), reaching -1 at T/2.
double Triangle(double t, double period) {
  const double phase = std::fmod(t / period, 1.0);
  return phase < 0.5 ? 1.0 - 4.0 * phase : -3.0 + 4.0 * phase;
}

}  // namespace

const char* ToString(LffcGroup group) {
  switch (group) {
    case LffcGroup::kConstantVelocity: return "constant velocity";
    case LffcGroup::kSinusoid: return "sinusoid";
    case LffcGroup::kVaryingSupply: return "varying supply";
  }
  return "";
}

const char* ToString(ReferenceModel reference) {
  return reference == ReferenceModel::kDesigned ? "designed (eq 2.39 form)" : "eq 5.11";
}

Expected<void> LffcOptions::Validate() const {
  if (!(transient_s >= 0.0)) return UsageError("--transient-s: expected >= 0 s");
  if (!(near_null_fraction >= 0.0 && near_null_fraction < 1.0)) return UsageError("near-null fraction: expected [0, 1)");
  if (!(in_zone_fraction > 0.0 && in_zone_fraction <= 1.0)) return UsageError("--in-zone-fraction: expected (0, 1]");
  if (!(tip_link_length_m > 0.0)) return UsageError("--tip-length-m: expected a positive length");
  if (!(end_margin_rad >= 0.0)) return UsageError("end margin: expected >= 0 rad");
  if (!std::isfinite(temperature_degC)) return UsageError("--temperature-degC: expected a number");
  return {};
}

std::vector<LffcCase> ThesisLffcMatrix() {
  std::vector<LffcCase> cases;
  for (const double supply : thesis::kConstantVelocitySupplies_Pa) {
    for (const double speed : thesis::kConstantVelocities_rad_s) {
      for (const double sign : {1.0, -1.0}) {
        LffcCase c;
        c.name = Format("const%+.1f_%.2fMPa", sign * speed, supply * 1e-6);
        c.group = LffcGroup::kConstantVelocity;
        c.velocity_rad_s = sign * speed;
        c.supply_Pa = supply;
        cases.push_back(c);
      }
    }
  }
  // The sinusoids as the thesis ran them, then (beyond the thesis) with the faster reference
  // model of eq 5.11: the spool's lag behind the reference model is what they measure.
  for (const ReferenceModel reference : {ReferenceModel::kDesigned, ReferenceModel::kEq511}) {
    for (std::size_t i = 0; i < std::size(thesis::kSinusoidFrequencies_Hz); ++i) {
      LffcCase c;
      c.name = Format("sine%.1fHz_%.2fMPa", thesis::kSinusoidFrequencies_Hz[i], thesis::kSinusoidSupply_Pa * 1e-6) +
               (reference == ReferenceModel::kDesigned ? "" : "_eq5.11");
      c.group = LffcGroup::kSinusoid;
      c.amplitude_rad = thesis::kSinusoidAmplitude_rad;
      c.frequency_Hz = thesis::kSinusoidFrequencies_Hz[i];
      c.supply_Pa = thesis::kSinusoidSupply_Pa;
      c.reference = reference;
      if (reference == ReferenceModel::kDesigned) c.thesis_pct = thesis::kSinusoidMeanRsre_pct[i];
      cases.push_back(c);
    }
  }
  for (const ReferenceModel reference : {ReferenceModel::kDesigned, ReferenceModel::kEq511}) {
    for (const double speed : thesis::kVaryingSupplyVelocities_rad_s) {
      LffcCase c;
      c.name = Format("varying%+.1f", speed) + (reference == ReferenceModel::kDesigned ? "_designed" : "_eq5.11");
      c.group = LffcGroup::kVaryingSupply;
      c.velocity_rad_s = speed;
      c.supply_Pa = 0.5 * (kVaryingSupplyLow_Pa + kVaryingSupplyHigh_Pa);
      c.supply_swing_Pa = 0.5 * (kVaryingSupplyHigh_Pa - kVaryingSupplyLow_Pa);
      c.supply_period_s = kVaryingSupplyPeriod_s;
      c.reference = reference;
      cases.push_back(c);
    }
  }
  return cases;
}

LffcResult RunLffcCase(const sim::Rig& rig, const vm_feedforward_controller& controller, const LffcCase& spec,
                       const LffcOptions& options, std::uint64_t stream) {
  const ArmGeometry& g = rig.arm.geometry;
  const double period = rig.integration.control_period_s;
  const bool sinusoid = spec.group == LffcGroup::kSinusoid;
  // Desired angle and velocity; where the arm starts (at rest) and how long the case runs.
  double start = 0.0, duration = 0.0, peak_speed = 0.0;
  const double centre = 0.5 * (g.theta_min_rad + g.theta_max_rad);
  const double omega = 2.0 * std::numbers::pi * spec.frequency_Hz;
  if (sinusoid) {
    start = centre - spec.amplitude_rad;
    duration = thesis::kSinusoidDuration_s;
    peak_speed = spec.amplitude_rad * omega;
  } else {
    start = spec.velocity_rad_s > 0.0 ? g.theta_min_rad : g.theta_max_rad;
    duration = (g.theta_max_rad - g.theta_min_rad - options.end_margin_rad) / std::abs(spec.velocity_rad_s);
    peak_speed = std::abs(spec.velocity_rad_s);
  }
  const auto desired_angle = [&](double t) {
    return sinusoid ? centre - spec.amplitude_rad * std::cos(omega * t) : start + spec.velocity_rad_s * t;
  };
  const auto desired_velocity = [&](double t) {
    return sinusoid ? spec.amplitude_rad * omega * std::sin(omega * t) : spec.velocity_rad_s;
  };
  const auto supply = [&](double t) {
    return spec.supply_swing_Pa == 0.0 ? spec.supply_Pa
                                       : spec.supply_Pa + spec.supply_swing_Pa * Triangle(t, spec.supply_period_s);
  };

  vm_feedforward_controller params = controller;
  if (spec.reference == ReferenceModel::kEq511) {
    const TransferFunction eq511{{thesis::kFastReferenceNumerator},
                                 {std::begin(thesis::kFastReferenceDenominator),
                                  std::end(thesis::kFastReferenceDenominator)}};
    params.spool = WithReferenceModel(controller.spool, eq511);
  }
  sim::RigSimulator simulator(rig, sim::Circuit::kCylinder,
                              sim::OperatingConditions{supply(0.0), options.temperature_degC, 0.0, start},
                              options.seed, stream);
  vm_feedforward_state state{};
  LffcResult r;
  r.spec = spec;
  LffcTrace& tr = r.trace;
  const int periods = static_cast<int>(std::floor(duration / period)) + 1;
  for (int k = 0; k < periods; ++k) {
    const double t = k * period;
    simulator.SetSupplyPressure(supply(t));
    const sim::SensorReadings reading = simulator.Sense();
    const vm_feedforward_input input{desired_velocity(t), reading.angle_rad, reading.supply_Pa,
                                     reading.port_a_Pa,   reading.tank_Pa,   reading.spool_m};
    vm_feedforward_output output{};
    vm_feedforward_step(&params, &state, &input, &output);
    simulator.Advance(output.voltage_V);
    tr.t_s.push_back(t);
    tr.desired_rad_s.push_back(input.theta_dot_desired_rad_per_s);
    tr.desired_angle_rad.push_back(desired_angle(t));
    tr.measured_angle_rad.push_back(reading.angle_rad);
    tr.supply_Pa.push_back(reading.supply_Pa);
    tr.blank_Pa.push_back(reading.port_a_Pa);
    tr.dp_Pa.push_back(output.dp_Pa);
    tr.flow_desired_m3_per_s.push_back(output.flow_desired_m3_per_s);
    tr.spool_command_m.push_back(output.spool_command_m);
    tr.spool_m.push_back(reading.spool_m);
    tr.in_zone.push_back(static_cast<char>(output.in_zone != 0));
  }
  tr.measured_rad_s = CentredSlope(tr.measured_angle_rad, period,
                                   static_cast<int>(std::lround(kVelocityHalfWindow_s / period)));

  // The figures: evaluated periods, %RSRE, zone fraction.
  const double t_end = duration - kVelocityHalfWindow_s;  // the slope's window stays inside the run
  double sum = 0.0;
  int in_zone = 0;
  tr.rsre_pct.assign(tr.t_s.size(), 0.0);
  tr.evaluated.assign(tr.t_s.size(), 0);
  for (std::size_t k = 0; k < tr.t_s.size(); ++k) {
    const double wd = tr.desired_rad_s[k];
    // An arm that reached an end stop early (it ran fast) is not tracking anything any more.
    const bool off_stops = tr.measured_angle_rad[k] > g.theta_min_rad + options.end_margin_rad &&
                           tr.measured_angle_rad[k] < g.theta_max_rad - options.end_margin_rad;
    const bool evaluated = tr.t_s[k] >= options.transient_s && tr.t_s[k] <= t_end && off_stops &&
                           std::abs(wd) >= options.near_null_fraction * peak_speed && wd != 0.0;
    if (!evaluated) continue;
    const double rsre = 100.0 * std::abs(tr.measured_rad_s[k] - wd) / std::abs(wd);
    tr.rsre_pct[k] = rsre;
    tr.evaluated[k] = 1;
    sum += rsre;
    r.max_rsre_pct = std::max(r.max_rsre_pct, rsre);
    in_zone += tr.in_zone[k];
    ++r.evaluated_periods;
  }
  if (r.evaluated_periods > 0) {
    r.mean_rsre_pct = sum / r.evaluated_periods;
    r.in_zone_fraction = static_cast<double>(in_zone) / r.evaluated_periods;
  }
  r.in_zone = r.evaluated_periods > 0 && r.in_zone_fraction >= options.in_zone_fraction;
  // Drift: mean angle error over the last 0.1 s (the RVDT's noise averaged out).
  const std::size_t tail = std::min<std::size_t>(tr.t_s.size(), static_cast<std::size_t>(std::lround(0.1 / period)));
  for (std::size_t k = tr.t_s.size() - tail; k < tr.t_s.size(); ++k) {
    r.drift_rad += (tr.measured_angle_rad[k] - tr.desired_angle_rad[k]) / static_cast<double>(tail);
  }
  for (std::size_t k = 0; k < tr.t_s.size(); ++k) {
    r.tip_error_m = std::max(r.tip_error_m, options.tip_link_length_m * std::abs(std::sin(tr.measured_angle_rad[k]) -
                                                                              std::sin(tr.desired_angle_rad[k])));
  }
  return r;
}

Expected<std::vector<LffcResult>> RunLffcMatrix(const sim::Rig& rig, const vm_feedforward_controller& controller,
                                                const std::vector<LffcCase>& cases, const LffcOptions& options) {
  if (Expected<void> valid = options.Validate(); !valid) return std::unexpected(valid.error());
  std::vector<LffcResult> results;
  for (std::size_t i = 0; i < cases.size(); ++i) results.push_back(RunLffcCase(rig, controller, cases[i], options, i));
  return results;
}

}  // namespace valvemap::proof
