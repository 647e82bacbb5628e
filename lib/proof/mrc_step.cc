#include "proof/mrc_step.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <memory>

#include "sim/rig_simulator.h"
#include "stage/lti_simulation.h"

namespace valvemap::proof {

SpoolStepResult RunSpoolStep(const vm_spool_controller& controller, const SpoolPlant& plant, double step_m,
                             double step_time_s, double duration_s) {
  const double period = controller.period_s;
  const int periods = static_cast<int>(std::lround(duration_s / period)) + 1;
  SpoolStepResult r;
  SpoolStepTrace& tr = r.trace;
  vm_spool_controller_state state{};
  SpoolSample sample;  // at rest at 0
  for (int k = 0; k < periods; ++k) {
    const double t = k * period;
    const double command = t >= step_time_s ? step_m : 0.0;
    double voltage = 0.0, reference = 0.0;
    const vm_status status =
        vm_spool_controller_step(&controller, &state, command, sample.measured_m, &voltage, &reference);
    VALVEMAP_CHECK((status & VM_STATUS_INVALID_ARGUMENT) == 0);
    if (status & VM_STATUS_SATURATED) ++r.saturated_periods;
    tr.t_s.push_back(t);
    tr.command_m.push_back(command);
    tr.reference_m.push_back(reference);
    tr.measured_m.push_back(sample.measured_m);
    tr.true_m.push_back(sample.true_m);
    tr.voltage_V.push_back(voltage);
    sample = plant(voltage);
  }
  // The step as a recording shows it (the first period with the new command), as score-step reads it.
  const std::optional<StepMetrics> spool = MeasureCommandedStep(tr.t_s, tr.command_m, tr.true_m);
  const std::optional<StepMetrics> reference = MeasureCommandedStep(tr.t_s, tr.command_m, tr.reference_m);
  VALVEMAP_CHECK(spool && reference);  // step_m != 0 inside the record
  r.spool = *spool;
  r.reference = *reference;
  return r;
}

SpoolPlant TransferFunctionPlant(const TransferFunction& plant, double period_s) {
  auto system = std::make_shared<DiscreteSystem>(DiscretiseZoh(plant, period_s));
  auto x = std::make_shared<Eigen::VectorXd>(Eigen::VectorXd::Zero(system->phi.rows()));
  return [system, x](double voltage_V) {
    *x = system->phi * *x + system->gamma_late * voltage_V;
    const double y = system->c.dot(*x);
    return SpoolSample{y, y};
  };
}

SpoolPlant PortsBlockedRig(const sim::Rig& rig, double supply_Pa, double temperature_degC, std::uint64_t seed,
                           std::uint64_t stream) {
  auto simulator = std::make_shared<sim::RigSimulator>(
      rig, sim::Circuit::kPortsBlocked, sim::OperatingConditions{supply_Pa, temperature_degC, 0.0, 0.0}, seed, stream);
  return [simulator](double voltage_V) {
    simulator->Advance(voltage_V);
    const sim::SensorReadings readings = simulator->Sense();
    return SpoolSample{readings.spool_m, simulator->truth().spool_m};
  };
}

Expected<void> MrcStepOptions::Validate() const {
  if (steps_m.empty() || supplies_Pa.empty()) return UsageError("mrc-step: expected at least one step and one supply");
  for (const double s : steps_m) {
    if (!(s > 0.0 && s < 4e-3)) return UsageError("--steps-mm: expected steps in (0, 4) mm (the spool's travel)");
  }
  for (const double p : supplies_Pa) {
    if (!(p > 0.0 && p < 50e6)) return UsageError("--supply-MPa: expected supplies in (0, 50) MPa");
  }
  if (!(duration_s > step_time_s && step_time_s >= 0.0)) {
    return UsageError("--duration-s: expected a record longer than the step time");
  }
  return {};
}

Expected<MrcStepSummary> RunMrcSteps(const sim::Rig& rig, const vm_spool_controller& controller,
                                     const MrcStepOptions& options) {
  if (Expected<void> valid = options.Validate(); !valid) return std::unexpected(valid.error());
  MrcStepSummary summary;
  std::uint64_t stream = 0;
  for (const double step : options.steps_m) {
    std::vector<double> rise_times;
    for (const double supply : options.supplies_Pa) {
      MrcStepCase c;
      char name[64];
      std::snprintf(name, sizeof name, "%.2fmm@%.2fMPa", step * 1e3, supply * 1e-6);
      c.name = name;
      c.step_m = step;
      c.supply_Pa = supply;
      c.result =
          RunSpoolStep(controller, PortsBlockedRig(rig, supply, options.temperature_degC, options.seed, stream++), step,
                       options.step_time_s, options.duration_s);
      // A response that never reached 90 % has no rise time: it counts as the whole record.
      rise_times.push_back(c.result.spool.rose ? c.result.spool.rise_time_s : options.duration_s - options.step_time_s);
      summary.cases.push_back(std::move(c));
    }
    const auto [fastest, slowest] = std::minmax_element(rise_times.begin(), rise_times.end());
    summary.rise_time_spread_s.push_back(*slowest - *fastest);
  }
  return summary;
}

}  // namespace valvemap::proof
