#include "sim/procedures.h"

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <functional>
#include <iterator>
#include <memory>
#include <numbers>

#include "base/json_document.h"
#include "base/number_text.h"
#include "base/provenance.h"
#include "base/sha256.h"
#include "kinematics/arm_kinematics.h"
#include "signal/noise_source.h"
#include "sim/rig_simulator.h"
#include "sim/spool_controller.h"

namespace valvemap::sim {
namespace {

constexpr double kMPa = 1e6;
constexpr double kMm = 1e-3;
constexpr double kDegree_rad = std::numbers::pi / 180.0;
// The low-flow runs end this far below the top of the arm's range.
constexpr double kLowFlowStopMargin_rad = 0.5 * kDegree_rad;
// Cylinder position loop of the flow-estimator test (Fig. 3.24); tuned on the default rig:
// crossover near 10 rad/s on the full edge's flow gain, the deadband taking the spool through
// the overlap and most of the notches.
constexpr CylinderLoopGains kSinusoidLoop{0.08, 0.2, 3.5e-3, 1.0e-3};

std::string ListWithUnit(const std::vector<double>& si, double scale, const std::string& unit) {
  std::string text;
  for (std::size_t i = 0; i < si.size(); ++i) text += (i ? ", " : "") + SixDigits(si[i] / scale);
  return text + " " + unit;
}

// A recorded column: header, unit, digits, and what it records.
struct ColumnSpec {
  const char* name;
  const char* unit;
  int digits;
  std::function<double(const SensorReadings&, const PlantState&, double command_V)> value;
};

// The truth recorded as q_valve_true: by default the net flow out of valve port A.
using FlowTruth = std::function<double(const PlantState&)>;
double NetPortAFlow(const PlantState& s) { return s.valve_flow_m3_per_s; }

std::vector<ColumnSpec> ColumnsFor(Circuit circuit, const FlowTruth& valve_flow) {
  using R = const SensorReadings&;
  using S = const PlantState&;
  constexpr int kMeasured = 7, kTruth = 9, kTime = 10;
  std::vector<ColumnSpec> columns = {
      {"t", "s", kTime, [](R r, S, double) { return r.t_s; }},
      {"v", "V", kMeasured, [](R, S, double v) { return v; }},
      {"x", "mm", kMeasured, [](R r, S, double) { return r.spool_m; }},
      {"ps", "MPa", kMeasured, [](R r, S, double) { return r.supply_Pa; }},
      {"temp", "degC", kMeasured, [](R r, S, double) { return r.temperature_degC; }},
  };
  if (circuit == Circuit::kPortsBlocked) {
    columns.push_back({"dp_pilot", "MPa", kMeasured, [](R r, S, double) { return r.pilot_pressure_Pa; }});
    columns.push_back({"dp_pilot_true", "MPa", kTruth, [](R, S s, double) { return s.pilot_pressure_Pa; }});
    columns.push_back({"x_true", "mm", kTruth, [](R, S s, double) { return s.spool_m; }});
    return columns;
  }
  columns.push_back({"p1", "MPa", kMeasured, [](R r, S, double) { return r.port_a_Pa; }});
  columns.push_back({"p2", "MPa", kMeasured, [](R r, S, double) { return r.port_b_Pa; }});
  columns.push_back({"pt", "MPa", kMeasured, [](R r, S, double) { return r.tank_Pa; }});
  columns.push_back({"dp", "MPa", kMeasured, [](R r, S, double) { return r.meter_in_drop_Pa; }});
  columns.push_back({"q", "L/min", kMeasured, [](R r, S, double) { return r.flow_m3_per_s; }});
  if (circuit == Circuit::kCylinder) {
    columns.push_back({"cyl", "mm", kMeasured, [](R r, S, double) { return r.cylinder_m; }});
    columns.push_back({"theta", "deg", kMeasured, [](R r, S, double) { return r.angle_rad; }});
  }
  columns.push_back({"x_true", "mm", kTruth, [](R, S s, double) { return s.spool_m; }});
  columns.push_back({"dp_true", "MPa", kTruth, [](R, S s, double) { return s.meter_in_drop_Pa; }});
  columns.push_back({"p1_true", "MPa", kTruth, [](R, S s, double) { return s.port_a_Pa; }});
  columns.push_back({"p2_true", "MPa", kTruth, [](R, S s, double) { return s.port_b_Pa; }});
  columns.push_back({"q_true", "L/min", kTruth, [](R, S s, double) { return s.metered_flow_m3_per_s; }});
  if (circuit == Circuit::kCylinder) {
    columns.push_back({"q_valve_true", "L/min", kTruth, [valve_flow](R, S s, double) { return valve_flow(s); }});
  }
  return columns;
}

// The valve tests' instruments: port, supply and tank pressures and the circuit's meter.
std::vector<ColumnSpec> ValveTestColumns() {
  using R = const SensorReadings&;
  using S = const PlantState&;
  constexpr int kMeasured = 7, kTruth = 9, kTime = 10;
  return {
      {"t", "s", kTime, [](R r, S, double) { return r.t_s; }},
      {"v", "V", kMeasured, [](R, S, double v) { return v; }},
      {"x", "mm", kMeasured, [](R r, S, double) { return r.spool_m; }},
      {"ps", "MPa", kMeasured, [](R r, S, double) { return r.supply_Pa; }},
      {"pt", "MPa", kMeasured, [](R r, S, double) { return r.tank_Pa; }},
      {"p1", "MPa", kMeasured, [](R r, S, double) { return r.port_a_Pa; }},
      {"p2", "MPa", kMeasured, [](R r, S, double) { return r.port_b_Pa; }},
      {"q", "L/min", kMeasured, [](R r, S, double) { return r.flow_m3_per_s; }},
      {"temp", "degC", kMeasured, [](R r, S, double) { return r.temperature_degC; }},
      {"dp_pilot", "MPa", kMeasured, [](R r, S, double) { return r.pilot_pressure_Pa; }},
      {"x_true", "mm", kTruth, [](R, S s, double) { return s.spool_m; }},
      {"p1_true", "MPa", kTruth, [](R, S s, double) { return s.port_a_Pa; }},
      {"p2_true", "MPa", kTruth, [](R, S s, double) { return s.port_b_Pa; }},
      {"q_true", "L/min", kTruth, [](R, S s, double) { return s.metered_flow_m3_per_s; }},
  };
}

// One run to simulate.
struct RunSpec {
  std::string name;
  Circuit circuit = Circuit::kPortsBlocked;
  OperatingConditions conditions;
  double duration_s = 0.0;
  double sample_rate_Hz = 0.0;
  // Given the rig and the control period, the controller for this run.
  std::function<Controller(const Rig&)> make_controller;
  std::function<void(double t_s, RigSimulator&)> schedule;  // optional: set points over time
  std::function<bool(const PlantState&)> stop;              // optional: end the run early
  FlowTruth valve_flow = NetPortAFlow;                      // q_valve_true (kCylinder)
  std::vector<ColumnSpec> columns;                          // empty: ColumnsFor(circuit)
  std::function<double(double t_s)> spool_command;          // optional: recorded as x_cmd
  std::vector<std::pair<std::string, std::string>> metadata;
};

std::string RigHash(const Rig& rig) {
  const Expected<std::string> text = SerializeDocument(RigToJson(rig));
  VALVEMAP_CHECK(text.has_value());  // a validated rig is finite
  return Sha256Hex(*text);
}

// Run `index` of `count` of `procedure`, drawing its noise from `stream`.
SimulatedRun Simulate(const SimulationSetup& setup, const Rig& rig, const std::string& procedure, std::size_t index,
                      std::size_t count, std::size_t stream, const RunSpec& spec) {
  const double period = rig.integration.control_period_s;
  RigSimulator sim(rig, spec.circuit, spec.conditions, setup.seed, stream);
  const Controller controller = spec.make_controller(rig);
  const auto periods = static_cast<long long>(std::llround(spec.duration_s / period));
  const long long decimation = std::max(1LL, std::llround(1.0 / (spec.sample_rate_Hz * period)));

  std::vector<ColumnSpec> specs = spec.columns.empty() ? ColumnsFor(spec.circuit, spec.valve_flow) : spec.columns;
  if (spec.spool_command) {
    specs.insert(specs.begin() + 2,
                 ColumnSpec{"x_cmd", "mm", 9,
                            [command = spec.spool_command](const SensorReadings& r, const PlantState&, double) {
                              return command(r.t_s);
                            }});
  }
  std::vector<std::vector<double>> values(specs.size());
  for (long long k = 0; k <= periods; ++k) {
    if (spec.schedule) spec.schedule(static_cast<double>(k) * period, sim);
    const SensorReadings readings = sim.Sense();
    const double command = controller(readings);
    if (k % decimation == 0) {
      for (std::size_t c = 0; c < specs.size(); ++c)
        values[c].push_back(specs[c].value(readings, sim.truth(), command));
    }
    if (spec.stop && spec.stop(sim.truth())) break;
    sim.Advance(command);
  }

  SimulatedRun run;
  run.name = procedure + "_" + spec.name;
  run.metadata = {
      {"generator", std::string("valvesim ") + ToolkitVersion() + " (SIMULATED data, not a rig measurement)"},
      {"procedure", procedure},
      {"run", std::to_string(index + 1) + " of " + std::to_string(count)},
      {"seed", std::to_string(setup.seed)},
      {"noise_stream", std::to_string(stream)},
      {"rig", setup.rig_source},
      {"rig_sha256", "sha256:" + RigHash(rig)},
      {"control_period", WithUnit(period, "s")},
      {"sample_period", WithUnit(static_cast<double>(decimation) * period, "s")},
  };
  run.metadata.insert(run.metadata.end(), spec.metadata.begin(), spec.metadata.end());
  if (spec.circuit == Circuit::kCylinder) {
    run.metadata.push_back({"piston_area_m2", SignificantDigits(sim.cylinder_cap_area_m2(), 9)});
    run.metadata.push_back({"line_delay", WithUnit(sim.line_delay_s(), "s")});
  }
  if (spec.circuit == Circuit::kPortsBlocked) {
    run.metadata.push_back({"dp_pilot", "primary-stage differential pressure (spool ends), the main stage's drive"});
  }
  run.metadata.push_back({"truth_columns", "*_true are noise-free simulator truth"});
  for (std::size_t c = 0; c < specs.size(); ++c) {
    run.columns.push_back(OutputColumn{specs[c].name, specs[c].unit, std::move(values[c]), specs[c].digits});
  }
  return run;
}

// Run i of `specs` draws noise stream first_stream + i.
std::vector<SimulatedRun> SimulateAll(const SimulationSetup& setup, const Rig& rig, const std::string& procedure,
                                      const std::vector<RunSpec>& specs, std::size_t first_stream = 0) {
  std::vector<SimulatedRun> runs;
  for (std::size_t i = 0; i < specs.size(); ++i) {
    runs.push_back(Simulate(setup, rig, procedure, i, specs.size(), first_stream + i, specs[i]));
  }
  return runs;
}

// An open-loop command as a function of time.
std::function<Controller(const Rig&)> OpenLoop(std::function<double(double)> command) {
  return [command = std::move(command)](const Rig&) {
    return Controller([command](const SensorReadings& r) { return command(r.t_s); });
  };
}

std::function<Controller(const Rig&)> HoldSpool(double spool_m) {
  return [spool_m](const Rig& rig) {
    return MakeSpoolPositionController([spool_m](double) { return spool_m; }, SpoolLoopGains{},
                                       rig.integration.control_period_s);
  };
}

Expected<void> Require(bool condition, const std::string& message) {
  if (!condition) return UsageError(message);
  return {};
}

bool AllPositive(const std::vector<double>& values) {
  return !values.empty() &&
         std::all_of(values.begin(), values.end(), [](double v) { return std::isfinite(v) && v > 0.0; });
}

std::vector<std::pair<std::string, std::string>> Conditions(double supply_Pa, double temperature_degC) {
  return {{"supply_pressure", WithUnit(supply_Pa / kMPa, "MPa")}, {"temperature", WithUnit(temperature_degC, "degC")}};
}

// One valve test (flow-triangle, pressure-gain, internal-leakage): the command triangle open
// loop at the regulated valve drop.
RunSpec ValveTest(Circuit circuit, const CommandTriangle& triangle, const ValveTestConditions& c, double tank_Pa,
                  double relief_override_Pa_s_per_m3) {
  RunSpec spec;
  spec.name = "dp" + SixDigits(c.valve_drop_Pa / kMPa) + "MPa";
  spec.circuit = circuit;
  const double supply = tank_Pa + c.valve_drop_Pa;
  spec.conditions = {supply, c.temperature_degC, 0.0, 0.0};
  spec.duration_s = triangle.duration_s();
  spec.sample_rate_Hz = c.sample_rate_Hz;
  spec.make_controller = OpenLoop([triangle](double t) { return triangle.CommandAt(t); });
  // The relief valve gives supply = set point - override x draw (rig_simulator.cc SolveSupply):
  // raising the set point by override x draw holds the supply, one control period behind.
  spec.schedule = [supply, relief_override_Pa_s_per_m3](double, RigSimulator& sim) {
    sim.SetSupplyPressure(supply + relief_override_Pa_s_per_m3 * sim.truth().tank_return_m3_per_s);
  };
  spec.columns = ValveTestColumns();
  spec.metadata = Conditions(supply, c.temperature_degC);
  spec.metadata.push_back({"valve_drop", WithUnit(c.valve_drop_Pa / kMPa, "MPa")});
  spec.metadata.push_back({"supply", "pressure-compensated: ps - pt held at the valve drop"});
  spec.metadata.push_back({"command_triangle", "0 V to " + SixDigits(triangle.peak_V) + " V to " +
                                                   SixDigits(-triangle.peak_V) + " V to 0 V by " +
                                                   SixDigits(triangle.step_V) + " V, " + SixDigits(triangle.hold_s) +
                                                   " s each"});
  return spec;
}

}  // namespace

int CommandTriangle::steps_per_peak() const { return static_cast<int>(std::lround(peak_V / step_V)); }

double CommandTriangle::duration_s() const { return (4.0 * steps_per_peak() + 1.0) * hold_s; }

double CommandTriangle::CommandAt(double t_s) const {
  const int n = steps_per_peak();
  const int k = std::min(static_cast<int>(std::floor(t_s / hold_s)), 4 * n);
  const int level = k <= n ? k : k <= 3 * n ? 2 * n - k : k - 4 * n;  // in steps
  return level * step_V;
}

Expected<void> CommandTriangle::Validate(const std::string& procedure) const {
  if (auto ok = Require(std::isfinite(peak_V) && std::isfinite(step_V) && step_V > 0.0 && peak_V >= step_V,
                        procedure + ": need 0 < step <= peak voltage");
      !ok) {
    return ok;
  }
  return Require(std::isfinite(hold_s) && hold_s > 0.0, procedure + ": the hold of each step must be positive");
}

Expected<void> ValveTestConditions::Validate(const std::string& procedure) const {
  if (auto ok =
          Require(std::isfinite(valve_drop_Pa) && valve_drop_Pa > 0.0, procedure + ": valve drop must be positive");
      !ok) {
    return ok;
  }
  return Require(std::isfinite(sample_rate_Hz) && sample_rate_Hz > 0.0, procedure + ": sample rate must be positive");
}

Expected<void> FlowTriangleOptions::Validate() const {
  if (auto ok = triangle.Validate("flow-triangle"); !ok) return ok;
  return conditions.Validate("flow-triangle");
}

Expected<void> PressureGainOptions::Validate() const {
  if (auto ok = triangle.Validate("pressure-gain"); !ok) return ok;
  return conditions.Validate("pressure-gain");
}

Expected<void> InternalLeakageOptions::Validate() const {
  if (auto ok = triangle.Validate("internal-leakage"); !ok) return ok;
  if (auto ok = conditions.Validate("internal-leakage"); !ok) return ok;
  return Require(std::isfinite(meter_full_scale_m3_per_s) && meter_full_scale_m3_per_s > 0.0,
                 "internal-leakage: meter full scale must be positive");
}

const std::vector<double>& SimulatedRun::Values(const std::string& column_name) const {
  const auto found =
      std::find_if(columns.begin(), columns.end(), [&](const OutputColumn& c) { return c.name == column_name; });
  VALVEMAP_CHECK(found != columns.end());
  return found->values;
}

Expected<void> StaticFlowOptions::Validate() const {
  if (auto ok = Require(AllPositive(spool_m), "static-flow: spool positions must be positive"); !ok) return ok;
  if (auto ok = Require(AllPositive(load_Pa), "static-flow: load pressures must be positive"); !ok) return ok;
  if (auto ok = Require(supply_Pa > *std::max_element(load_Pa.begin(), load_Pa.end()),
                        "static-flow: every load pressure must be below the supply pressure");
      !ok)
    return ok;
  if (auto ok = Require(step_duration_s >= 10.0, "static-flow: each load step lasts >= 10 s (Sec. 3.2.1)"); !ok)
    return ok;
  return Require(sample_rate_Hz > 0.0, "static-flow: sample rate must be positive");
}

Expected<void> LowFlowOptions::Validate() const {
  if (auto ok = Require(AllPositive(spool_m), "low-flow: spool positions must be positive"); !ok) return ok;
  if (auto ok = Require(AllPositive(supply_Pa), "low-flow: supply pressures must be positive"); !ok) return ok;
  if (auto ok = Require(max_duration_s > 0.0, "low-flow: duration must be positive"); !ok) return ok;
  if (auto ok = Require(extension || retraction, "low-flow: record the extension or the retraction runs, or both"); !ok)
    return ok;
  return Require(sample_rate_Hz > 0.0, "low-flow: sample rate must be positive");
}

Expected<void> PrimaryStaticOptions::Validate() const {
  if (auto ok = Require(AllPositive(supply_Pa), "primary-static: supply pressures must be positive"); !ok) return ok;
  if (auto ok = Require(repeats >= 1, "primary-static: repeats must be >= 1"); !ok) return ok;
  if (auto ok = Require(step_V > 0.0 && max_V >= step_V, "primary-static: need 0 < step <= max voltage"); !ok)
    return ok;
  if (auto ok = Require(step_duration_s > 0.0, "primary-static: step duration must be positive"); !ok) return ok;
  return Require(sample_rate_Hz > 0.0, "primary-static: sample rate must be positive");
}

Expected<void> PrimaryStepOptions::Validate() const {
  if (auto ok = Require(!command_V.empty(), "primary-step: give at least one step voltage"); !ok) return ok;
  if (auto ok = Require(supply_Pa > 0.0, "primary-step: supply pressure must be positive"); !ok) return ok;
  if (auto ok =
          Require(duration_s > step_time_s && step_time_s >= 0.0, "primary-step: the step must come before the end");
      !ok)
    return ok;
  return Require(sample_rate_Hz > 0.0, "primary-step: sample rate must be positive");
}

Expected<void> PrimaryRampOptions::Validate() const {
  if (auto ok = Require(peak_V > 0.0 && ramp_rate_V_per_s > 0.0, "primary-ramp: peak and rate must be positive"); !ok)
    return ok;
  if (auto ok = Require(supply_Pa > 0.0, "primary-ramp: supply pressure must be positive"); !ok) return ok;
  return Require(sample_rate_Hz > 0.0, "primary-ramp: sample rate must be positive");
}

Expected<void> MainStepOptions::Validate() const {
  if (auto ok = Require(!temperature_degC.empty(), "main-step: give at least one temperature"); !ok) return ok;
  if (auto ok = Require(supply_Pa > 0.0, "main-step: supply pressure must be positive"); !ok) return ok;
  if (auto ok = Require(duration_s > step_time_s && step_time_s >= 0.0, "main-step: the step must come before the end");
      !ok)
    return ok;
  return Require(sample_rate_Hz > 0.0, "main-step: sample rate must be positive");
}

Expected<void> KinematicsOptions::Validate() const {
  if (auto ok = Require(AllPositive(supply_Pa), "kinematics: supply pressures must be positive"); !ok) return ok;
  if (auto ok =
          Require(duration_s > 0.0 && sample_rate_Hz > 0.0, "kinematics: duration and sample rate must be positive");
      !ok)
    return ok;
  if (auto ok = Require(min_spool_m > 0.0 && max_spool_m >= min_spool_m, "kinematics: need 0 < min spool <= max spool");
      !ok)
    return ok;
  if (auto ok = Require(min_hold_s > 0.0 && max_hold_s >= min_hold_s, "kinematics: need 0 < min hold <= max hold"); !ok)
    return ok;
  if (auto ok = Require(turn_margin_rad >= 0.0, "kinematics: the turn margin must not be negative"); !ok) return ok;
  return Require(rvdt_noise_rad >= 0.0 && cylinder_lvdt_noise_m >= 0.0,
                 "kinematics: sensor noise must not be negative");
}

Expected<void> SinusoidOptions::Validate() const {
  if (auto ok = Require(AllPositive(frequency_Hz), "sinusoid: frequencies must be positive"); !ok) return ok;
  if (auto ok = Require(AllPositive(supply_Pa), "sinusoid: supply pressures must be positive"); !ok) return ok;
  if (auto ok = Require(amplitude_m > 0.0 && duration_s > 0.0, "sinusoid: amplitude and duration must be positive");
      !ok)
    return ok;
  return Require(sample_rate_Hz > 0.0, "sinusoid: sample rate must be positive");
}

Expected<std::vector<SimulatedRun>> SimulateStaticFlow(const SimulationSetup& setup, const StaticFlowOptions& o) {
  if (auto ok = o.Validate(); !ok) return std::unexpected(ok.error());
  std::vector<RunSpec> specs;
  for (const double x : o.spool_m) {
    RunSpec spec;
    spec.name = "x" + SixDigits(x / kMm) + "mm";
    spec.circuit = Circuit::kLoadValve;
    spec.conditions = {o.supply_Pa, o.temperature_degC, o.load_Pa.front(), 0.0};
    spec.duration_s = o.step_duration_s * static_cast<double>(o.load_Pa.size());
    spec.sample_rate_Hz = o.sample_rate_Hz;
    spec.make_controller = HoldSpool(x);
    spec.schedule = [o](double t, RigSimulator& sim) {
      const auto step = std::min(static_cast<std::size_t>(t / o.step_duration_s), o.load_Pa.size() - 1);
      sim.SetLoadPressure(o.load_Pa[step]);
    };
    spec.metadata = Conditions(o.supply_Pa, o.temperature_degC);
    spec.metadata.push_back({"spool_setpoint", WithUnit(x / kMm, "mm")});
    spec.metadata.push_back({"load_pressures", ListWithUnit(o.load_Pa, kMPa, "MPa")});
    spec.metadata.push_back({"load_step_duration", WithUnit(o.step_duration_s, "s")});
    specs.push_back(std::move(spec));
  }
  return SimulateAll(setup, setup.rig, "static-flow", specs);
}

Expected<std::vector<SimulatedRun>> SimulateLowFlow(const SimulationSetup& setup, const LowFlowOptions& o) {
  if (auto ok = o.Validate(); !ok) return std::unexpected(ok.error());
  const ArmGeometry& arm = setup.rig.arm.geometry;
  const double top = arm.theta_max_rad - kLowFlowStopMargin_rad;
  const double bottom = arm.theta_min_rad + kLowFlowStopMargin_rad;
  // One direction's runs: spool at sign * x from the arm at rest at `start`.
  const auto runs_for = [&](double sign) {
    std::vector<RunSpec> specs;
    for (const double x : o.spool_m) {
      for (const double ps : o.supply_Pa) {
        RunSpec spec;
        spec.name = "x" + SixDigits(x / kMm) + "mm_ps" + SixDigits(ps / kMPa) + "MPa";
        spec.circuit = Circuit::kCylinder;
        spec.conditions = {ps, o.temperature_degC, 0.0, sign > 0 ? arm.theta_min_rad : arm.theta_max_rad};
        spec.duration_s = o.max_duration_s;
        spec.sample_rate_Hz = o.sample_rate_Hz;
        spec.make_controller = HoldSpool(sign * x);
        spec.metadata = Conditions(ps, o.temperature_degC);
        spec.metadata.push_back({"spool_setpoint", WithUnit(sign * x / kMm, "mm")});
        if (sign > 0) {
          spec.stop = [top](const PlantState& s) { return s.angle_rad >= top; };
          spec.valve_flow = [](const PlantState& s) { return s.p_to_a_m3_per_s; };
          spec.metadata.push_back({"direction", "extension: the arm raised, P->A meters in (dP = ps - p1)"});
          spec.metadata.push_back({"q_valve_true", "flow through the P->A edge, positive from P to A"});
        } else {
          spec.stop = [bottom](const PlantState& s) { return s.angle_rad <= bottom; };
          spec.valve_flow = [](const PlantState& s) { return s.a_to_t_m3_per_s; };
          spec.metadata.push_back({"direction",
                                   "retraction: the arm lowered under its own weight, A->T meters out "
                                   "(dP = p1 - pt), the blank side emptying"});
          spec.metadata.push_back({"q_valve_true",
                                   "flow through the A->T edge, positive from A to T "
                                   "(q, the meter at the cap port, reads it negative)"});
        }
        specs.push_back(std::move(spec));
      }
    }
    return specs;
  };
  std::vector<SimulatedRun> runs;
  if (o.extension) runs = SimulateAll(setup, setup.rig, "low-flow", runs_for(1.0));
  if (o.retraction) {
    std::vector<SimulatedRun> out =
        SimulateAll(setup, setup.rig, "low-flow-out", runs_for(-1.0), o.spool_m.size() * o.supply_Pa.size());
    runs.insert(runs.end(), std::make_move_iterator(out.begin()), std::make_move_iterator(out.end()));
  }
  return runs;
}

Expected<std::vector<SimulatedRun>> SimulatePrimaryStatic(const SimulationSetup& setup, const PrimaryStaticOptions& o) {
  if (auto ok = o.Validate(); !ok) return std::unexpected(ok.error());
  const int steps = static_cast<int>(std::floor(o.max_V / o.step_V + 1e-9));
  std::vector<RunSpec> specs;
  for (const double ps : o.supply_Pa) {
    for (int repeat = 1; repeat <= o.repeats; ++repeat) {
      RunSpec spec;
      spec.name = "ps" + SixDigits(ps / kMPa) + "MPa_r" + std::to_string(repeat);
      spec.conditions = {ps, o.temperature_degC, 0.0, 0.0};
      spec.duration_s = o.step_duration_s * (steps + 1);
      spec.sample_rate_Hz = o.sample_rate_Hz;
      spec.make_controller = OpenLoop([o, steps](double t) {
        return o.step_V * std::min(std::floor(t / o.step_duration_s), static_cast<double>(steps));
      });
      spec.metadata = Conditions(ps, o.temperature_degC);
      spec.metadata.push_back({"staircase", "0 V to " + SixDigits(steps * o.step_V) + " V by " + SixDigits(o.step_V) +
                                                " V, " + SixDigits(o.step_duration_s) + " s each"});
      specs.push_back(std::move(spec));
    }
  }
  return SimulateAll(setup, setup.rig, "primary-static", specs);
}

Expected<std::vector<SimulatedRun>> SimulatePrimaryStep(const SimulationSetup& setup, const PrimaryStepOptions& o) {
  if (auto ok = o.Validate(); !ok) return std::unexpected(ok.error());
  // The primary stage's 5 ms lag needs a fast record: the DAQ and the command run at the
  // sample rate for this test.
  Rig rig = setup.rig;
  rig.integration.control_period_s = 1.0 / o.sample_rate_Hz;
  std::vector<RunSpec> specs;
  for (const double v : o.command_V) {
    RunSpec spec;
    spec.name = SixDigits(v) + "V";
    spec.conditions = {o.supply_Pa, o.temperature_degC, 0.0, 0.0};
    spec.duration_s = o.duration_s;
    spec.sample_rate_Hz = o.sample_rate_Hz;
    spec.make_controller = OpenLoop([v, step = o.step_time_s](double t) { return t >= step ? v : 0.0; });
    spec.metadata = Conditions(o.supply_Pa, o.temperature_degC);
    spec.metadata.push_back({"step", WithUnit(v, "V")});
    spec.metadata.push_back({"step_time", WithUnit(o.step_time_s, "s")});
    specs.push_back(std::move(spec));
  }
  return SimulateAll(setup, rig, "primary-step", specs);
}

Expected<std::vector<SimulatedRun>> SimulatePrimaryRamp(const SimulationSetup& setup, const PrimaryRampOptions& o) {
  if (auto ok = o.Validate(); !ok) return std::unexpected(ok.error());
  const double rise_s = o.peak_V / o.ramp_rate_V_per_s;
  std::vector<RunSpec> specs;
  for (const double sign : {1.0, -1.0}) {
    RunSpec spec;
    spec.name = sign > 0 ? "up" : "down";
    spec.conditions = {o.supply_Pa, o.temperature_degC, 0.0, 0.0};
    spec.duration_s = 2.0 * rise_s;
    spec.sample_rate_Hz = o.sample_rate_Hz;
    spec.make_controller = OpenLoop([sign, rise_s, o](double t) {
      return sign * o.ramp_rate_V_per_s * (t <= rise_s ? t : std::max(2.0 * rise_s - t, 0.0));
    });
    spec.metadata = Conditions(o.supply_Pa, o.temperature_degC);
    spec.metadata.push_back(
        {"ramp", "0 V to " + SixDigits(sign * o.peak_V) + " V and back at " + SixDigits(o.ramp_rate_V_per_s) + " V/s"});
    specs.push_back(std::move(spec));
  }
  return SimulateAll(setup, setup.rig, "primary-ramp", specs);
}

Expected<std::vector<SimulatedRun>> SimulateMainStep(const SimulationSetup& setup, const MainStepOptions& o) {
  if (auto ok = o.Validate(); !ok) return std::unexpected(ok.error());
  std::vector<RunSpec> specs;
  for (const double temperature : o.temperature_degC) {
    RunSpec spec;
    spec.name = SixDigits(temperature) + "degC";
    spec.conditions = {o.supply_Pa, temperature, 0.0, 0.0};
    spec.duration_s = o.duration_s;
    spec.sample_rate_Hz = o.sample_rate_Hz;
    spec.make_controller = OpenLoop([v = o.command_V, step = o.step_time_s](double t) { return t >= step ? v : 0.0; });
    spec.metadata = Conditions(o.supply_Pa, temperature);
    spec.metadata.push_back({"step", WithUnit(o.command_V, "V")});
    spec.metadata.push_back({"step_time", WithUnit(o.step_time_s, "s")});
    specs.push_back(std::move(spec));
  }
  return SimulateAll(setup, setup.rig, "main-step", specs);
}

Expected<std::vector<SimulatedRun>> SimulateSinusoid(const SimulationSetup& setup, const SinusoidOptions& o) {
  if (auto ok = o.Validate(); !ok) return std::unexpected(ok.error());
  const ArmGeometry& arm = setup.rig.arm.geometry;
  const double retracted = CylinderLengthFromAngle(arm, arm.theta_min_rad);
  const double stroke = CylinderLengthFromAngle(arm, arm.theta_max_rad) - retracted;
  if (auto ok = Require(2.0 * o.amplitude_m < stroke,
                        "sinusoid: the amplitude must fit in the stroke of " + WithUnit(stroke / kMm, "mm"));
      !ok) {
    return std::unexpected(ok.error());
  }
  const double middle = 0.5 * stroke;
  const double start_angle = AngleFromCylinderLength(arm, retracted + middle);
  std::vector<RunSpec> specs;
  for (const double f : o.frequency_Hz) {
    for (const double ps : o.supply_Pa) {
      RunSpec spec;
      spec.name = SixDigits(f) + "Hz_ps" + SixDigits(ps / kMPa) + "MPa";
      spec.circuit = Circuit::kCylinder;
      spec.conditions = {ps, o.temperature_degC, 0.0, start_angle};
      spec.duration_s = o.duration_s;
      spec.sample_rate_Hz = o.sample_rate_Hz;
      const double amplitude = o.amplitude_m;
      spec.make_controller = [=](const Rig& rig) {
        return MakeCylinderPositionController(
            [=](double t) { return middle + amplitude * std::sin(2.0 * std::numbers::pi * f * t); }, kSinusoidLoop,
            SpoolLoopGains{}, rig.integration.control_period_s);
      };
      spec.metadata = Conditions(ps, o.temperature_degC);
      spec.metadata.push_back({"frequency_Hz", SixDigits(f)});
      spec.metadata.push_back({"cylinder_reference", WithUnit(middle / kMm, "mm") + " + " +
                                                         WithUnit(amplitude / kMm, "mm") + " sin(2 pi f t)"});
      specs.push_back(std::move(spec));
    }
  }
  return SimulateAll(setup, setup.rig, "sinusoid", specs);
}

Expected<std::vector<SimulatedRun>> SimulateFlowTriangle(const SimulationSetup& setup, const FlowTriangleOptions& o) {
  if (auto ok = o.Validate(); !ok) return std::unexpected(ok.error());
  const SupplyParameters& supply = setup.rig.supply;
  RunSpec spec = ValveTest(Circuit::kPortsConnected, o.triangle, o.conditions, supply.tank_pressure_Pa,
                           supply.relief_override_Pa_s_per_m3);
  spec.metadata.push_back({"circuit", "ports A and B joined through the flow meter (q: flow from A to B)"});
  return SimulateAll(setup, setup.rig, "flow-triangle", {spec});
}

Expected<std::vector<SimulatedRun>> SimulatePressureGain(const SimulationSetup& setup, const PressureGainOptions& o) {
  if (auto ok = o.Validate(); !ok) return std::unexpected(ok.error());
  const SupplyParameters& supply = setup.rig.supply;
  RunSpec spec = ValveTest(Circuit::kPortsBlocked, o.triangle, o.conditions, supply.tank_pressure_Pa,
                           supply.relief_override_Pa_s_per_m3);
  spec.metadata.push_back({"circuit", "ports A and B blocked (q: the tank return, the internal leakage)"});
  return SimulateAll(setup, setup.rig, "pressure-gain", {spec});
}

Expected<std::vector<SimulatedRun>> SimulateInternalLeakage(const SimulationSetup& setup,
                                                            const InternalLeakageOptions& o) {
  if (auto ok = o.Validate(); !ok) return std::unexpected(ok.error());
  // The low-range meter: the rig's meter scaled to its full scale (relative noise unchanged).
  Rig rig = setup.rig;
  SensorParameters& meter = rig.sensors;
  const double scale = o.meter_full_scale_m3_per_s / meter.flow_full_scale_m3_per_s;
  meter.flow_full_scale_m3_per_s = o.meter_full_scale_m3_per_s;
  meter.flow_floor_m3_per_s *= scale;
  meter.flow_quantum_m3_per_s *= scale;
  RunSpec spec = ValveTest(Circuit::kPortsBlocked, o.triangle, o.conditions, rig.supply.tank_pressure_Pa,
                           rig.supply.relief_override_Pa_s_per_m3);
  spec.metadata.push_back({"circuit", "ports A and B blocked (q: the tank return, the internal leakage)"});
  spec.metadata.push_back({"leakage_meter_full_scale", WithUnit(o.meter_full_scale_m3_per_s / 1.0 / 60000.0, "L/min")});
  return SimulateAll(setup, rig, "internal-leakage", {spec});
}

Expected<void> FreqResponseOptions::Validate() const {
  if (auto ok = Require(rated_spool_m > 0.0, "freq-response: the rated command must be positive"); !ok) return ok;
  if (auto ok =
          Require(AllPositive(amplitude_pct) && *std::max_element(amplitude_pct.begin(), amplitude_pct.end()) <= 100.0,
                  "freq-response: amplitudes must be in (0, 100] % of the rated command");
      !ok) {
    return ok;
  }
  for (const std::string& signal : signals) {
    if (auto ok = Require(signal == "chirp" || signal == "multisine",
                          "freq-response: unknown signal \"" + signal + "\" (expected chirp or multisine)");
        !ok) {
      return ok;
    }
  }
  for (const std::string& circuit : circuits) {
    if (auto ok = Require(circuit == "blocked" || circuit == "flow",
                          "freq-response: unknown circuit \"" + circuit + "\" (expected blocked or flow)");
        !ok) {
      return ok;
    }
  }
  if (auto ok =
          Require(!signals.empty() && !circuits.empty(), "freq-response: give at least one signal and one circuit");
      !ok)
    return ok;
  if (auto ok =
          Require(sample_rate_Hz > 0.0 && duration_s > 0.0, "freq-response: sample rate and duration must be positive");
      !ok)
    return ok;
  if (auto ok = Require(f_low_Hz > 0.0 && f_high_Hz > f_low_Hz && f_high_Hz < 0.5 * sample_rate_Hz,
                        "freq-response: need 0 < f_low < f_high < half the sample rate");
      !ok) {
    return ok;
  }
  if (auto ok = Require(multisine_lines >= 2, "freq-response: a multisine needs at least 2 lines"); !ok) return ok;
  return Require(supply_Pa > load_Pa && load_Pa > 0.0, "freq-response: need 0 < load pressure < supply pressure");
}

std::function<double(double)> FreqResponseReference(const FreqResponseOptions& o, const std::string& signal,
                                                    double amplitude_m) {
  constexpr double kTwoPi = 2.0 * std::numbers::pi;
  if (signal == "chirp") {
    const double k = std::log(o.f_high_Hz / o.f_low_Hz) / o.duration_s;
    const double f0 = o.f_low_Hz;
    return [=](double t) { return amplitude_m * std::sin(kTwoPi * f0 * std::expm1(k * t) / k); };
  }
  // Lines on the 1/T grid, log-spaced (duplicates after rounding dropped).
  std::vector<double> lines;
  for (int i = 0; i < o.multisine_lines; ++i) {
    const double f = o.f_low_Hz * std::pow(o.f_high_Hz / o.f_low_Hz, static_cast<double>(i) / (o.multisine_lines - 1));
    const double on_grid = std::max(1.0, std::round(f * o.duration_s)) / o.duration_s;
    if (lines.empty() || on_grid > lines.back()) lines.push_back(on_grid);
  }
  const auto count = static_cast<double>(lines.size());
  const auto sum = [lines, count](double t) {
    double value = 0.0;
    for (std::size_t k = 0; k < lines.size(); ++k) {
      const double kk = static_cast<double>(k + 1);
      value += std::cos(kTwoPi * lines[k] * t - std::numbers::pi * kk * (kk - 1.0) / count);
    }
    return value;
  };
  // Peak over one record at the sample rate, so the reference never exceeds the amplitude.
  double peak = 0.0;
  const auto samples = static_cast<long long>(std::llround(o.duration_s * o.sample_rate_Hz));
  for (long long i = 0; i <= samples; ++i)
    peak = std::max(peak, std::abs(sum(static_cast<double>(i) / o.sample_rate_Hz)));
  return [sum, scale = amplitude_m / peak](double t) { return scale * sum(t); };
}

Expected<std::vector<SimulatedRun>> SimulateFreqResponse(const SimulationSetup& setup, const FreqResponseOptions& o) {
  if (auto ok = o.Validate(); !ok) return std::unexpected(ok.error());
  std::vector<RunSpec> specs;
  for (const std::string& signal : o.signals) {
    for (const double pct : o.amplitude_pct) {
      const double amplitude = pct / 100.0 * o.rated_spool_m;
      const std::function<double(double)> reference = FreqResponseReference(o, signal, amplitude);
      for (const std::string& circuit : o.circuits) {
        RunSpec spec;
        spec.name = signal + "_" + SixDigits(pct) + "pct_" + circuit;
        spec.circuit = circuit == "blocked" ? Circuit::kPortsBlocked : Circuit::kLoadValve;
        spec.conditions = {o.supply_Pa, o.temperature_degC, circuit == "blocked" ? 0.0 : o.load_Pa, 0.0};
        spec.duration_s = o.duration_s;
        spec.sample_rate_Hz = o.sample_rate_Hz;
        spec.spool_command = reference;
        spec.make_controller = [reference](const Rig& rig) {
          return MakeSpoolPositionController(reference, SpoolLoopGains{}, rig.integration.control_period_s);
        };
        spec.metadata = Conditions(o.supply_Pa, o.temperature_degC);
        if (circuit == "flow") spec.metadata.push_back({"load_pressure", WithUnit(o.load_Pa / kMPa, "MPa")});
        spec.metadata.push_back({"excitation", signal == "chirp" ? "logarithmic chirp"
                                                                 : "Schroeder-phased multisine, " +
                                                                       std::to_string(o.multisine_lines) + " lines"});
        spec.metadata.push_back({"band", SixDigits(o.f_low_Hz) + " .. " + SixDigits(o.f_high_Hz) + " Hz"});
        spec.metadata.push_back({"amplitude", WithUnit(amplitude / kMm, "mm") + " (" + SixDigits(pct) +
                                                  " % of the rated " + WithUnit(o.rated_spool_m / kMm, "mm") + ")"});
        const SpoolLoopGains gains;
        spec.metadata.push_back({"spool_loop", "PI, P = " + SixDigits(gains.proportional_V_per_m) + " V/m, I = " +
                                                   SixDigits(gains.integral_V_per_m_s) + " V/(m s), command limit " +
                                                   WithUnit(gains.command_limit_V, "V") + " (Sec. 2.3)"});
        specs.push_back(std::move(spec));
      }
    }
  }
  return SimulateAll(setup, setup.rig, "freq-response", specs);
}

namespace {

// The operator of the kinematics run: a random spool opening held for a random time, its sign
// turned at either end of the arm's range (KinematicsOptions).
class RandomOperator {
 public:
  RandomOperator(const KinematicsOptions& o, const ArmGeometry& arm, NoiseSource noise)
      : o_(o),
        top_(arm.theta_max_rad - o.turn_margin_rad),
        bottom_(arm.theta_min_rad + o.turn_margin_rad),
        noise_(std::move(noise)) {}
  // The spool reference [m] for the readings of this period.
  double SpoolReference(const SensorReadings& r) {
    if (direction_ > 0 && r.angle_rad >= top_) direction_ = -1.0;
    if (direction_ < 0 && r.angle_rad <= bottom_) direction_ = 1.0;
    if (r.t_s >= next_change_s_) {
      opening_m_ = o_.min_spool_m + (o_.max_spool_m - o_.min_spool_m) * noise_.Uniform();
      next_change_s_ = r.t_s + o_.min_hold_s + (o_.max_hold_s - o_.min_hold_s) * noise_.Uniform();
    }
    return direction_ * opening_m_;
  }

 private:
  KinematicsOptions o_;
  double top_, bottom_;
  NoiseSource noise_;
  double direction_ = 1.0;
  double opening_m_ = 0.0;
  double next_change_s_ = 0.0;
};

}  // namespace

Expected<std::vector<SimulatedRun>> SimulateKinematics(const SimulationSetup& setup, const KinematicsOptions& o) {
  if (auto ok = o.Validate(); !ok) return std::unexpected(ok.error());
  Rig rig = setup.rig;
  rig.sensors.rvdt_noise_rad = o.rvdt_noise_rad;
  rig.sensors.cylinder_lvdt_noise_m = o.cylinder_lvdt_noise_m;
  const ArmGeometry& arm = rig.arm.geometry;
  std::vector<RunSpec> specs;
  for (std::size_t i = 0; i < o.supply_Pa.size(); ++i) {
    const double ps = o.supply_Pa[i];
    RunSpec spec;
    spec.name = "ps" + SixDigits(ps / kMPa) + "MPa";
    spec.circuit = Circuit::kCylinder;
    spec.conditions = {ps, o.temperature_degC, 0.0, arm.theta_min_rad};
    spec.duration_s = o.duration_s;
    spec.sample_rate_Hz = o.sample_rate_Hz;
    const std::uint64_t operator_stream = o.supply_Pa.size() + i;
    spec.make_controller = [o, arm, seed = setup.seed, operator_stream](const Rig& r) {
      auto person = std::make_shared<RandomOperator>(o, arm, NoiseSource(seed, operator_stream));
      auto reading = std::make_shared<SensorReadings>();
      Controller spool =
          MakeSpoolPositionController([reading, person](double) { return person->SpoolReference(*reading); },
                                      SpoolLoopGains{}, r.integration.control_period_s);
      return Controller([reading, spool](const SensorReadings& now) {
        *reading = now;
        return spool(now);
      });
    };
    spec.metadata = Conditions(ps, o.temperature_degC);
    spec.metadata.push_back({"operator", "random spool opening " + WithUnit(o.min_spool_m / kMm, "mm") + " .. " +
                                             WithUnit(o.max_spool_m / kMm, "mm") + " held " +
                                             WithUnit(o.min_hold_s, "s") + " .. " + WithUnit(o.max_hold_s, "s") +
                                             ", turned " + WithUnit(o.turn_margin_rad / kDegree_rad, "deg") +
                                             " inside the range"});
    spec.metadata.push_back({"operator_stream", std::to_string(operator_stream)});
    spec.metadata.push_back({"rvdt_noise", WithUnit(o.rvdt_noise_rad / kDegree_rad, "deg")});
    spec.metadata.push_back({"cylinder_lvdt_noise", WithUnit(o.cylinder_lvdt_noise_m / 1e-6, "um")});
    specs.push_back(std::move(spec));
  }
  return SimulateAll(setup, rig, "kinematics", specs);
}

Expected<std::vector<std::string>> WriteRuns(const std::vector<SimulatedRun>& runs, const std::string& directory) {
  std::error_code error;
  std::filesystem::create_directories(directory, error);
  if (error) return BadInput("cannot create directory " + directory + ": " + error.message());
  std::vector<std::string> paths;
  for (const SimulatedRun& run : runs) {
    const std::string path = (std::filesystem::path(directory) / (run.name + ".csv")).string();
    if (Expected<void> written = WriteRecording(path, run.metadata, run.columns); !written) {
      return std::unexpected(written.error());
    }
    paths.push_back(path);
  }
  return paths;
}

}  // namespace valvemap::sim
