// The rig procedures of the source thesis, each returning its recordings in memory (one SimulatedRun
// per CSV file) so that other stages' tests can generate data in-process, and WriteRuns to put
// them in a folder. Every procedure is reproducible from its seed: run i of a procedure draws
// its noise from stream i of that seed (noise_source.h).
//
// Columns (read by log/csv_reader.h with no overrides; units in brackets):
//   all:            t [s], v [V] (command), x [mm] (spool LVDT), ps [MPa], temp [degC]
//   spool loop:     x_cmd [mm] (the spool reference of the freq-response runs), after v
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
//   valve tests (flow-triangle, pressure-gain, internal-leakage): t, v, x, ps, pt, p1, p2,
//                   q [L/min] (the circuit's meter), temp, dp_pilot, x_true, p1_true, p2_true,
//                   q_true; no dp column (the reader derives p1 - p2, the load pressure)
// The *_true columns are noise-free truth, named so that no role alias matches them.
#pragma once

#include <cstdint>
#include <functional>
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
  std::string name;                                           // file stem, e.g. "main-step_30.2degC"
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

// A quasi-static command triangle (the ISO 10770-1 static tests' slow triangle, as a staircase):
// the command climbs from 0 to +peak_V, falls to -peak_V and climbs back to 0 in steps of
// step_V, each held hold_s. The main stage's time constant beta*/k is about 4.9 s (eqs 2.34-2.35),
// so a continuous triangle would lag by 4.9 s of command rate on each branch and widen the
// loop it measures; holding each step 3 time constants leaves 5 % of one step.
struct CommandTriangle {
  double peak_V = 0.2;
  double step_V = 0.005;
  double hold_s = 15.0;
  int steps_per_peak() const;          // peak_V / step_V, rounded
  double duration_s() const;           // (4 steps_per_peak + 1) hold_s
  double CommandAt(double t_s) const;  // [V]
  Expected<void> Validate(const std::string& procedure) const;
};

// What the three valve tests share. The supply is regulated (a pressure-compensated pump: the
// relief's set point raised by its override times the valve's draw, each control period) so
// that ps - pt stays at valve_drop_Pa whatever the valve draws.
struct ValveTestConditions {
  // ISO 10770-1 states servo-valve rated flow at a 7 MPa valve drop (3.5 MPa per metering
  // edge); the supply, 7.1 MPa with the 0.1 MPa tank, is near the thesis's highest (6.89 MPa).
  double valve_drop_Pa = 7e6;
  double temperature_degC = 38.0;  // the cooler set point (Sec. 2.2.2.1): K_T = 1
  // 30 samples per 15 s step. The 60 Hz pickup aliases to a constant at any whole rate, but it
  // is common to every pressure channel and cancels in ps - pt and p1 - p2.
  double sample_rate_Hz = 2.0;
  Expected<void> Validate(const std::string& procedure) const;
};

// Flow versus command (ISO 10770-1): ports A and B joined through the flow meter
// (Circuit::kPortsConnected), the triangle through both polarities: rated flow, flow gain,
// linearity, symmetry, hysteresis, threshold and the flow deadband. One run.
struct FlowTriangleOptions {
  CommandTriangle triangle;
  ValveTestConditions conditions;
  Expected<void> Validate() const;
};

// Pressure gain (ISO 10770-1): ports blocked, a fine triangle through null: the load pressure
// p1 - p2 against spool and command, where the covered edges' clearance leakage sets it
// (spool_flow_law.h), and the threshold at the reversals. One run.
struct PressureGainOptions {
  CommandTriangle triangle{0.06, 0.002, 15.0};
  ValveTestConditions conditions;
  Expected<void> Validate() const;
};

// Internal leakage (ISO 10770-1): ports blocked, the triangle over the command range, the
// tank return through a low-range meter: the rig's flow meter with its full scale (and floor,
// quantum and spikes with it) scaled to meter_full_scale_m3_per_s. One run.
struct InternalLeakageOptions {
  CommandTriangle triangle;
  ValveTestConditions conditions;
  double meter_full_scale_m3_per_s = 0.1 / 60000.0;  // 0.1 L/min
  Expected<void> Validate() const;
};
// Frequency-response test of the spool loop (ISO 10770-1's dynamic test; the loop of Sec. 2.3,
// P = 1e4 V/m with the PI of spool_controller.h): the spool reference x_cmd swept by a
// logarithmic chirp (instantaneous frequency f_low (f_high / f_low)^(t / T)) or a multisine
// (lines log-spaced between f_low and f_high on the record's 1/T grid, Schroeder phases
// -pi k (k - 1) / K, scaled to the peak), at each amplitude given as a percentage of the rated
// command, ports blocked and with flow through the load valve. The rated command
// rated_spool_m (1 mm) is the reference amplitude called 100 %: at 25 % the loop's command
// (P times the error, which nears the reference at high frequency) stays inside the primary
// stage's 3 V linear range, so the small-amplitude test is linear; at 90 % the command clamps
// at 3 V and the spool speed at A_p K_p 3 V / beta* (eq 2.34), the large-signal rate
// saturation. One run per (signal, amplitude, circuit), named
// "freq-response_<signal>_<pct>pct_<blocked|flow>"; run i draws noise stream i.
struct FreqResponseOptions {
  double rated_spool_m = 1.0e-3;
  std::vector<double> amplitude_pct = {25.0, 90.0};
  std::vector<std::string> signals = {"chirp", "multisine"};
  std::vector<std::string> circuits = {"blocked", "flow"};
  double f_low_Hz = 0.2;
  double f_high_Hz = 40.0;
  int multisine_lines = 40;
  double duration_s = 60.0;
  double supply_Pa = 6.89e6;
  double load_Pa = 3.45e6;         // the load valve's setting (with flow)
  double temperature_degC = 38.0;  // K_T = 1 (Sec. 2.2.2.1)
  double sample_rate_Hz = 1000.0;  // the control rate (Sec. 2.3)
  Expected<void> Validate() const;
};

// The reference x_cmd(t) [m] of one freq-response run (what the procedure records).
std::function<double(double)> FreqResponseReference(const FreqResponseOptions& options, const std::string& signal,
                                                    double amplitude_m);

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
Expected<std::vector<SimulatedRun>> SimulatePrimaryStatic(const SimulationSetup& setup,
                                                          const PrimaryStaticOptions& options);
Expected<std::vector<SimulatedRun>> SimulatePrimaryStep(const SimulationSetup& setup,
                                                        const PrimaryStepOptions& options);
Expected<std::vector<SimulatedRun>> SimulatePrimaryRamp(const SimulationSetup& setup,
                                                        const PrimaryRampOptions& options);
Expected<std::vector<SimulatedRun>> SimulateMainStep(const SimulationSetup& setup, const MainStepOptions& options);
Expected<std::vector<SimulatedRun>> SimulateSinusoid(const SimulationSetup& setup, const SinusoidOptions& options);
Expected<std::vector<SimulatedRun>> SimulateFlowTriangle(const SimulationSetup& setup,
                                                         const FlowTriangleOptions& options);
Expected<std::vector<SimulatedRun>> SimulatePressureGain(const SimulationSetup& setup,
                                                         const PressureGainOptions& options);
Expected<std::vector<SimulatedRun>> SimulateInternalLeakage(const SimulationSetup& setup,
                                                            const InternalLeakageOptions& options);
Expected<std::vector<SimulatedRun>> SimulateFreqResponse(const SimulationSetup& setup,
                                                         const FreqResponseOptions& options);
Expected<std::vector<SimulatedRun>> SimulateKinematics(const SimulationSetup& setup, const KinematicsOptions& options);

// Writes <directory>/<run.name>.csv for every run (creating the directory), each atomically.
// Returns the paths written.
Expected<std::vector<std::string>> WriteRuns(const std::vector<SimulatedRun>& runs, const std::string& directory);

}  // namespace valvemap::sim
