// The rig procedures of the source thesis, each returning its recordings in memory (one SimulatedRun
// per CSV file) so that other stages' tests can generate data in-process, and WriteRuns to put
// them in a folder. Every procedure is reproducible from its seed: run i of a procedure draws
// its noise from stream i of that seed (noise_source.h).
//
// Columns (read by log/csv_reader.h with no overrides; units in brackets):
//   all:            t [s], v [V] (command), x [mm] (spool LVDT), ps [MPa], temp [degC]
//   ports blocked:  dp_pilot [MPa] (primary-stage dP, the main stage's drive; not "dp", which is
//                   the orifice pressure drop), dp_pilot_true [MPa], x_true [mm]
//   load valve and cylinder: p1 [MPa], p2 [MPa] (valve ports A, B), pt [MPa], dp [MPa] (meter-in
//                   edge: ps - p1 for x >= 0, ps - p2 for x < 0, from the transducers),
//                   q [L/min] (flow meter), x_true [mm], dp_true [MPa], p1_true [MPa],
//                   p2_true [MPa], q_true [L/min] (true flow where the meter is)
//   cylinder also:  cyl [mm] (cylinder LVDT, extension), theta [deg] (RVDT),
//                   q_valve_true [L/min] (true flow at valve port A, before the line delay:
//                   the net flow out of port A, except in low-flow runs, where it is the flow
//                   through the edge the run meters, positive in that edge's direction: P->A
//                   in the extension runs, A->T in the retraction runs)
// The *_true columns are noise-free truth, named so that no role alias matches them.
#pragma once

#include <cstdint>
#include <numbers>
#include <string>
#include <utility>
#include <vector>

#include "base/error.h"
#include "log/csv_writer.h"
#include "sim/rig.h"

namespace valvemap::sim {

// One recording.
struct SimulatedRun {
  std::string name;  // file stem, e.g. "main-step_30.2degC"
  std::vector<std::pair<std::string, std::string>> metadata;  // "# key: value unit" lines
  std::vector<OutputColumn> columns;                          // SI values
  // The column named `name` (without unit); programmer error when absent.
  const std::vector<double>& Values(const std::string& column_name) const;
};

// What every procedure needs besides its own options.
struct SimulationSetup {
  Rig rig = DefaultRig();
  std::string rig_source = "default";  // the --rig file, or "default" (data/rig/thesis.json)
  std::uint64_t seed = 1;
};

// Static flow test (Sec. 3.2.1, Fig. 3.2): spool held at each position by a PI loop, load
// pressure raised in steps, each held step_duration_s (>= 10 s). One run per spool position.
struct StaticFlowOptions {
  std::vector<double> spool_m = {0.6e-3, 1.0e-3, 1.4e-3, 1.8e-3, 2.2e-3, 2.6e-3, 3.0e-3};
  std::vector<double> load_Pa = {0.5e6, 1.5e6, 2.5e6, 3.5e6, 4.5e6, 5.5e6};
  double supply_Pa = 6.89e6;
  double temperature_degC = 38.0;  // Sec. 3.2.1
  double step_duration_s = 12.0;
  double sample_rate_Hz = 50.0;
  Expected<void> Validate() const;
};

// Low-flow test (Sec. 3.2.3): the arm's cylinder as the load; spool 0.2..2.6 mm by 0.2 mm,
// supply 3.44..6.9 MPa by 0.69 MPa, 36 degC. Both metering edges of port A:
//  - extension runs "low-flow_x<mm>mm_ps<MPa>MPa": spool at +x (P->A meters in), the arm raised
//    from its lowest angle until the top of its range or max_duration_s;
//  - retraction runs "low-flow-out_x<mm>mm_ps<MPa>MPa": spool at -x (A->T meters out, the blank
//    side emptying), the arm lowered under its own weight from its highest angle until the
//    bottom of its range or max_duration_s. Their dp column is the meter-in drop of x < 0
//    (ps - p2); the A->T drop is p1 - pt (valvemap fit --edge AT).
// One run per (spool, supply) and direction. Noise streams: extension run i draws stream i,
// retraction run i stream (spool count x supply count) + i, whichever directions are recorded,
// so recording them separately gives the same files as recording both.
struct LowFlowOptions {
  std::vector<double> spool_m = {0.2e-3, 0.4e-3, 0.6e-3, 0.8e-3, 1.0e-3, 1.2e-3, 1.4e-3,
                                 1.6e-3, 1.8e-3, 2.0e-3, 2.2e-3, 2.4e-3, 2.6e-3};
  std::vector<double> supply_Pa = {3.44e6, 4.13e6, 4.82e6, 5.51e6, 6.20e6, 6.89e6};
  double temperature_degC = 36.0;
  double max_duration_s = 30.0;
  double sample_rate_Hz = 50.0;
  bool extension = true;   // record the extension (meter-in, P->A) runs
  bool retraction = true;  // record the retraction (meter-out, A->T) runs
  Expected<void> Validate() const;
};

// Primary-stage staircase (Sec. 2.2.1.5): 0 -> 2.5 V in 0.5 V steps, 5 s each, at several
// supply pressures, `repeats` runs each. One run per (supply, repeat).
struct PrimaryStaticOptions {
  std::vector<double> supply_Pa = {3.45e6, 5.17e6, 6.89e6};
  int repeats = 2;
  double step_V = 0.5;
  double max_V = 2.5;
  double step_duration_s = 5.0;
  double temperature_degC = 38.0;  // cooler set point (Sec. 2.2.2.1): K_T = 1
  double sample_rate_Hz = 100.0;
  Expected<void> Validate() const;
};

// Primary-stage steps (Sec. 2.2.2.1): 0.5, 1.5, 3 V at 4.48 MPa, 0.1 s records. Sampled at
// sample_rate_Hz (10 kHz: the control period is shortened to the sample period for this test).
struct PrimaryStepOptions {
  std::vector<double> command_V = {0.5, 1.5, 3.0};
  double supply_Pa = 4.48e6;
  double temperature_degC = 38.0;
  double duration_s = 0.1;
  double step_time_s = 0.01;
  double sample_rate_Hz = 10000.0;
  Expected<void> Validate() const;
};

// Primary-stage ramp (Sec. 2.2.1.5, Fig. 2.18): 0 -> +peak -> 0 and 0 -> -peak -> 0 at 5.17 MPa,
// hysteresis and saturation beyond 3 V. Two runs ("up", "down").
struct PrimaryRampOptions {
  double peak_V = 5.0;
  double ramp_rate_V_per_s = 1.0;
  double supply_Pa = 5.17e6;
  double temperature_degC = 38.0;
  double sample_rate_Hz = 100.0;
  Expected<void> Validate() const;
};

// Main-stage step (Sec. 2.2.3.2, Fig. 2.23): 0.5 V step at 4.48 MPa at several temperatures,
// 50 s records. One run per temperature.
struct MainStepOptions {
  double command_V = 0.5;
  double supply_Pa = 4.48e6;
  std::vector<double> temperature_degC = {28.6, 29.4, 30.2};
  double duration_s = 50.0;
  double step_time_s = 1.0;
  double sample_rate_Hz = 100.0;
  Expected<void> Validate() const;
};

// Flow-estimator test (Sec. 3.3.2): the cylinder tracks a sinusoid of 18 cm peak to peak about
// mid-stroke under a linear position loop (Fig. 3.24), at 0.1, 0.16, 0.2 Hz and 4.13, 5.52,
// 6.89 MPa. One run per (frequency, supply).
struct SinusoidOptions {
  std::vector<double> frequency_Hz = {0.1, 0.16, 0.2};
  std::vector<double> supply_Pa = {4.13e6, 5.52e6, 6.89e6};
  double amplitude_m = 0.09;
  double temperature_degC = 38.0;
  double duration_s = 25.0;
  double sample_rate_Hz = 100.0;
  Expected<void> Validate() const;
};

// Kinematics verification (thesis Sec. 4.1-4.2, Figs. 4.5-4.6): an RVDT on the boom pivot and an
// LVDT on the actuator record the arm moving over its range under an operator's random valve
// command. The operator holds a spool opening drawn uniformly from [min_spool_m, max_spool_m]
// for a time drawn uniformly from [min_hold_s, max_hold_s], raising the arm until it is within
// turn_margin_rad of the top of its range, then lowering it (negative opening) until it is that
// close to the bottom, and so on. The two instruments' noise is set here (overriding the rig's
// sensors; the run's rig_sha256 is of the rig as simulated). One run per entry of `supply_Pa`;
// the operator of run i draws from stream runs + i of the seed (the sensors from stream i).
struct KinematicsOptions {
  std::vector<double> supply_Pa = {5.17e6};
  double temperature_degC = 36.0;
  double duration_s = 60.0;
  double sample_rate_Hz = 100.0;
  double min_spool_m = 1.4e-3;  // above the notches (Sec. 3.2.3): the arm moves briskly
  double max_spool_m = 3.0e-3;
  double min_hold_s = 0.5;
  double max_hold_s = 2.0;
  double turn_margin_rad = 0.5 * std::numbers::pi / 180.0;
  double rvdt_noise_rad = 0.05 * std::numbers::pi / 180.0;  // 0.05 deg
  double cylinder_lvdt_noise_m = 10e-6;
  Expected<void> Validate() const;
};

// Each returns its runs, or a kUsage error when the options are out of range.
Expected<std::vector<SimulatedRun>> SimulateStaticFlow(const SimulationSetup& setup, const StaticFlowOptions& options);
Expected<std::vector<SimulatedRun>> SimulateLowFlow(const SimulationSetup& setup, const LowFlowOptions& options);
Expected<std::vector<SimulatedRun>> SimulatePrimaryStatic(const SimulationSetup& setup, const PrimaryStaticOptions& options);
Expected<std::vector<SimulatedRun>> SimulatePrimaryStep(const SimulationSetup& setup, const PrimaryStepOptions& options);
Expected<std::vector<SimulatedRun>> SimulatePrimaryRamp(const SimulationSetup& setup, const PrimaryRampOptions& options);
Expected<std::vector<SimulatedRun>> SimulateMainStep(const SimulationSetup& setup, const MainStepOptions& options);
Expected<std::vector<SimulatedRun>> SimulateSinusoid(const SimulationSetup& setup, const SinusoidOptions& options);
Expected<std::vector<SimulatedRun>> SimulateKinematics(const SimulationSetup& setup, const KinematicsOptions& options);

// Writes <directory>/<run.name>.csv for every run (creating the directory), each atomically.
// Returns the paths written.
Expected<std::vector<std::string>> WriteRuns(const std::vector<SimulatedRun>& runs, const std::string& directory);

}  // namespace valvemap::sim
