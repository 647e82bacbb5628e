// The runtime's model-reference spool controller (vm_spool_controller, thesis Sec. 2.3,
// Fig. 2.30) in the loop on a spool plant, stepped once per control period: the spool-step
// tests of Figs. 2.31-2.33 (ports blocked, small/medium/large steps at three supply pressures).
#pragma once

#include <cstdint>
#include <functional>
#include <iterator>
#include <string>
#include <vector>

#include "base/error.h"
#include "proof/step_metrics.h"
#include "proof/thesis_results.h"
#include "runtime/spool_controller.h"
#include "sim/rig.h"
#include "stage/transfer_function.h"

namespace valvemap::proof {

// One control period of a spool plant: applies `voltage_V` over the period and returns the
// spool position [m] the controller reads at the next period (and, for the figures, the true
// one). The plant starts at rest at 0 m.
struct SpoolSample {
  double measured_m = 0.0;
  double true_m = 0.0;
};
using SpoolPlant = std::function<SpoolSample(double voltage_V)>;

// Traces of one step, one sample per control period from t = 0.
struct SpoolStepTrace {
  std::vector<double> t_s, command_m, reference_m, measured_m, true_m, voltage_V;
};

struct SpoolStepResult {
  SpoolStepTrace trace;
  StepMetrics spool;          // of the true spool position (noise-free: the LVDT's noise is no
                              // property of the controller)
  StepMetrics reference;      // of the reference model's own output x_ref
  int saturated_periods = 0;  // periods with the voltage at a limit
};

// Command 0 until `step_time_s`, then `step_m`, for `duration_s` in all. Precondition: the
// controller is usable (vm_spool_controller_step returns no INVALID_ARGUMENT).
SpoolStepResult RunSpoolStep(const vm_spool_controller& controller, const SpoolPlant& plant, double step_m,
                             double step_time_s, double duration_s);

// The plant of a transfer function [m/V] (e.g. the thesis's corner plants, eqs 2.37-2.38),
// ZOH-exact at `period_s`, measured without noise.
SpoolPlant TransferFunctionPlant(const TransferFunction& plant, double period_s);

// The virtual rig with its ports blocked (sim/rig_simulator.h), at the supply pressure and oil
// temperature; noise stream `stream` of `seed`.
SpoolPlant PortsBlockedRig(const sim::Rig& rig, double supply_Pa, double temperature_degC, std::uint64_t seed,
                           std::uint64_t stream);

struct MrcStepOptions {
  std::vector<double> steps_m = {thesis::kMrcStepSmall_m, thesis::kMrcStepMedium_m, thesis::kMrcStepLarge_m};
  std::vector<double> supplies_Pa = {std::begin(thesis::kMrcStepSupplies_Pa), std::end(thesis::kMrcStepSupplies_Pa)};
  double temperature_degC = thesis::kClosedLoopOil_degC;
  double step_time_s = 0.1;
  double duration_s = 3.0;  // the designed low corner settles in ~1.5 s
  std::uint64_t seed = 1;

  // kUsage naming the field when a value is out of range (steps beyond the 4 mm travel, ...).
  Expected<void> Validate() const;
};

struct MrcStepCase {
  std::string name;  // e.g. "1.0mm@3.45MPa"
  double step_m = 0.0;
  double supply_Pa = 0.0;
  SpoolStepResult result;
};

struct MrcStepSummary {
  std::vector<MrcStepCase> cases;  // step-major: every supply for the first step, then the next
  // Per step size: max - min rise time over the supplies [s] (thesis: < 0.1 s).
  std::vector<double> rise_time_spread_s;
};

// The matrix of MrcStepOptions on the ports-blocked rig, case i on noise stream i.
Expected<MrcStepSummary> RunMrcSteps(const sim::Rig& rig, const vm_spool_controller& controller,
                                     const MrcStepOptions& options);

}  // namespace valvemap::proof
