#include "proof/lffc_run.h"

#include <algorithm>
#include <cmath>
#include <numbers>

#include "base/number_text.h"
#include "design/thesis_controller.h"
#include "export/reference_model_lag.h"
#include "proof/loop_parameters.h"
#include "proof/online_map_adaptation.h"
#include "sim/rig_simulator.h"

namespace valvemap::proof {
namespace {

// Varying supply (Sec. 5.5.3): the thesis turned the relief valve by hand (Fig. 5.25); here a
// triangle between the matrix's lowest and highest supplies, one cycle about every T_traj of
// the 0.2 rad/s case.
constexpr double kVaryingSupplyLow_Pa = thesis::kConstantVelocitySupplies_Pa[0];
constexpr double kVaryingSupplyHigh_Pa = thesis::kConstantVelocitySupplies_Pa[3];
constexpr double kVaryingSupplyPeriod_s = 4.0;

// Triangle wave of period T starting at +1 (t = 0), reaching -1 at T/2.
double Triangle(double t, double period) {
  const double phase = std::fmod(t / period, 1.0);
  return phase < 0.5 ? 1.0 - 4.0 * phase : -3.0 + 4.0 * phase;
}

}  // namespace

const char* ToString(LffcGroup group) {
  switch (group) {
    case LffcGroup::kConstantVelocity:
      return "constant velocity";
    case LffcGroup::kSinusoid:
      return "sinusoid";
    case LffcGroup::kVaryingSupply:
      return "varying supply";
  }
  return "";
}

const char* ToString(ReferenceModel reference) {
  return reference == ReferenceModel::kDesigned ? "designed (eq 2.39 form)" : "eq 5.11";
}

Expected<void> LffcOptions::Validate() const {
  if (!(transient_s >= 0.0)) return UsageError("--transient-s: expected >= 0 s");
  if (!(near_null_fraction >= 0.0 && near_null_fraction < 1.0))
    return UsageError("near-null fraction: expected [0, 1)");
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
        c.name = Printf("const%+.1f_%.2fMPa", sign * speed, supply * 1e-6);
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
      c.name = Printf("sine%.1fHz_%.2fMPa", thesis::kSinusoidFrequencies_Hz[i], thesis::kSinusoidSupply_Pa * 1e-6) +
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
      c.name = Printf("varying%+.1f", speed) + (reference == ReferenceModel::kDesigned ? "_designed" : "_eq5.11");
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

LffcScoringRules ScoringRules(const LffcOptions& options, const ArmGeometry& arm) {
  LffcScoringRules rules;
  rules.transient_s = options.transient_s;
  rules.end_margin_rad = options.end_margin_rad;
  rules.theta_min_rad = arm.theta_min_rad;
  rules.theta_max_rad = arm.theta_max_rad;
  rules.near_null_fraction = options.near_null_fraction;
  rules.in_zone_fraction = options.in_zone_fraction;
  rules.tip_link_length_m = options.tip_link_length_m;
  return rules;
}

namespace {

// One closed-loop run of `spec` with `params` (preview included) into `tr`; the figures are
// scored afterwards.
void SimulateLffcCase(const sim::Rig& rig, const vm_feedforward_controller& exported, const LffcCase& spec,
                      const LffcOptions& options, std::uint64_t stream, const LffcSession* session, LffcTrace& tr) {
  vm_feedforward_controller params = exported;
  OnlineMapAdaptation* adaptation = session != nullptr ? session->adaptation : nullptr;
  if (adaptation != nullptr) {
    adaptation->Restart();
    adaptation->Apply(&params);
  }
  const ArmGeometry& g = rig.arm.geometry;
  const double period = rig.integration.control_period_s;
  const bool sinusoid = spec.group == LffcGroup::kSinusoid;
  // Desired angle and velocity; where the arm starts (at rest) and how long the case runs.
  double start = 0.0, duration = 0.0;
  const double centre = 0.5 * (g.theta_min_rad + g.theta_max_rad);
  const double omega = 2.0 * std::numbers::pi * spec.frequency_Hz;
  if (sinusoid) {
    start = centre - spec.amplitude_rad;
    duration = thesis::kSinusoidDuration_s;
  } else {
    start = spec.velocity_rad_s > 0.0 ? g.theta_min_rad : g.theta_max_rad;
    duration = (g.theta_max_rad - g.theta_min_rad - options.end_margin_rad) / std::abs(spec.velocity_rad_s);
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
  sim::RigSimulator simulator(rig, sim::Circuit::kCylinder,
                              sim::OperatingConditions{supply(0.0), options.temperature_degC, 0.0, start}, options.seed,
                              stream);
  vm_feedforward_state state{};
  const int periods = static_cast<int>(std::floor(duration / period)) + 1;
  for (int k = 0; k < periods; ++k) {
    const double t = k * period;
    simulator.SetSupplyPressure(supply(t));
    if (session != nullptr) simulator.SetFlowGain(session->drift.Factor(session->start_s + t));
    const sim::SensorReadings reading = simulator.Sense();
    // The trajectory is planned: its velocity preview_s ahead is known now.
    const double ahead = params.preview_s > 0.0 ? desired_velocity(t + params.preview_s) : desired_velocity(t);
    const double reversal = params.reversal_lead_s > 0.0 ? desired_velocity(t + params.reversal_lead_s) : ahead;
    const vm_feedforward_input input{ahead,           reading.angle_rad, reading.supply_Pa, reading.port_a_Pa,
                                     reading.tank_Pa, reading.spool_m,   reversal};
    vm_feedforward_output output{};
    vm_feedforward_step(&params, &state, &input, &output);
    if (adaptation != nullptr) {
      adaptation->Step(reading);
      adaptation->Apply(&params);  // the next period's inverse uses the adapted maps
    }
    simulator.Advance(output.voltage_V);
    tr.t_s.push_back(t);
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
}

LffcScore Score(LffcTrace& tr, const LffcScoringRules& rules) {
  LffcScoreTrace scored;
  const LffcScore score =
      ScoreLffcRecord(tr.t_s, tr.desired_angle_rad, tr.measured_angle_rad, tr.in_zone, rules, &scored);
  tr.desired_rad_s = std::move(scored.desired_rad_s);
  tr.measured_rad_s = std::move(scored.measured_rad_s);
  tr.rsre_pct = std::move(scored.rsre_pct);
  tr.evaluated = std::move(scored.evaluated);
  return score;
}

}  // namespace

LffcResult RunLffcCase(const sim::Rig& rig, const vm_feedforward_controller& controller, const LffcCase& spec,
                       const LffcOptions& options, std::uint64_t stream, const LffcSession* session) {
  vm_feedforward_controller params = controller;
  if (spec.reference == ReferenceModel::kEq511) {
    const TransferFunction eq511{
        {thesis::kFastReferenceNumerator},
        {std::begin(thesis::kFastReferenceDenominator), std::end(thesis::kFastReferenceDenominator)}};
    params.spool = WithReferenceModel(controller.spool, eq511);
    // The preview is the lag of the reference model the loop runs.
    if (controller.preview_s > 0.0) params.preview_s = ReferenceModelLag_s(params.spool);
  }
  if (!options.preview) params.preview_s = 0.0;
  // Reading ahead is the preview's part: without it, no reversal lead either.
  if (!options.preview || !options.reversal_lead) params.reversal_lead_s = 0.0;
  const LffcScoringRules rules = ScoringRules(options, rig.arm.geometry);
  LffcResult r;
  r.spec = spec;
  r.preview_s = params.preview_s;
  r.reversal_lead_s = params.reversal_lead_s;
  SimulateLffcCase(rig, params, spec, options, stream, session, r.trace);
  static_cast<LffcScore&>(r) = Score(r.trace, rules);
  if (params.preview_s > 0.0 && session == nullptr) {
    params.preview_s = 0.0;
    params.reversal_lead_s = 0.0;
    LffcTrace without;
    SimulateLffcCase(rig, params, spec, options, stream, nullptr, without);
    r.without_preview = Score(without, rules);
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
