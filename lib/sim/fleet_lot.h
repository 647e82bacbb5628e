// A production lot of valves for end-of-line testing (`valvesim fleet`): every valve is the
// rig's valve with manufacturing spread drawn from stated distributions, recorded by two short
// procedures (a static-flow test, Sec. 3.2.1, and a main-stage step, Sec. 2.2.3.2), one folder
// per serial number:
//   DIR/valves/SN-0001/static-flow_x1.4mm.csv ... main-step_29.4degC.csv
//   DIR/truth.json   ("valvemap/fleet-truth/1": seed, distributions, every valve's drawn
//                     parameters, and the serial numbers out of tolerance by construction)
// The spread (FleetDistribution) is a normal draw truncated at truncation_sd standard
// deviations; a few valves (FleetOptions::out_of_tolerance) instead carry one parameter moved
// by the distribution's `defect`, far beyond any in-tolerance draw, so an acceptance limit set
// between the two rejects exactly those (data/fleet.toml).
//
// Reproducible: valve i's parameters come from noise stream i of the seed, its recordings from
// a seed drawn on that stream, and the defective valves from a stream of their own, so the same
// seed and count give the same files byte for byte.
#pragma once

#include <cstdint>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "base/error.h"
#include "sim/procedures.h"
#include "sim/rig.h"

namespace valvemap::sim {

// The four manufacturing parameters that vary from valve to valve.
enum class FleetParameter {
  kOrificeGradient,  // the metering edges' area gradients (notch and full edge), a factor
  kOverlap,          // the land's axial position: overlap and notch end shifted together [m]
  kSpringRate,       // the main stage's centring spring rate k (eq 2.34), a factor
  kDamping,          // the main stage's damping beta* (eq 2.35), a factor
};
std::string ToString(FleetParameter parameter);  // "orifice gradient", "overlap", ...

// A parameter's spread: nominal + sd z with z standard normal, |z| <= truncation_sd (redrawn
// beyond); a defective valve has nominal +- defect instead (sign drawn). Factors have nominal 1;
// the overlap shift is in metres with nominal 0.
struct FleetDistribution {
  FleetParameter parameter;
  double nominal = 0.0;
  double sd = 0.0;
  double truncation_sd = 2.0;
  double defect = 0.0;
  std::string unit;  // "1" for a factor, "m" for the shift
};

// Stated spread of a lot: gradients 2 % (a defect 15 %), overlap 0.02 mm (defect 0.2 mm),
// spring 2 % (defect 25 %), damping 3 % (defect 40 %).
std::vector<FleetDistribution> DefaultFleetDistributions();

struct FleetOptions {
  int valves = 200;
  int out_of_tolerance = 0;  // 0: 3 % of the lot, at least one
  std::vector<FleetDistribution> distributions = DefaultFleetDistributions();
  // The end-of-line procedures, short so that a lot of hundreds records in seconds: three spool
  // positions from 1.4 mm, where the full edge meters (Sec. 3.2.3), at three loads (nine
  // operating points for eq 3.8's six coefficients), and a 20 s main-stage step (about four
  // time constants beta*/k) at one of the thesis's temperatures.
  StaticFlowOptions static_flow{.spool_m = {1.4e-3, 2.2e-3, 3.0e-3},
                                .load_Pa = {1.5e6, 3.5e6, 5.5e6},
                                .step_duration_s = 10.0,
                                .sample_rate_Hz = 20.0};
  MainStepOptions main_step{.temperature_degC = {29.4}, .duration_s = 20.0};
  // kUsage error for a lot of no valves, more defective valves than valves, or bad procedures.
  Expected<void> Validate() const;
};

// One valve of the lot.
struct FleetValve {
  std::string serial;                // "SN-0001"
  std::uint64_t recording_seed = 0;  // the seed of its recordings' noise
  std::vector<double> drawn;         // one value per distribution, in FleetOptions order
  int defect = -1;                   // index of the distribution out of tolerance; -1: none
  Rig rig;                           // the base rig with the drawn parameters applied
};

// Draws the lot (no simulation): `base` with each valve's parameters applied.
Expected<std::vector<FleetValve>> DrawFleet(const Rig& base, std::uint64_t seed, const FleetOptions& options);

// The truth document "valvemap/fleet-truth/1" of a drawn lot, without provenance: "seed",
// "valves", "distributions" [{"parameter", "nominal", "sd", "truncation_sd", "defect", "unit"}],
// "out_of_tolerance" [{"serial", "parameter", "value", "unit"}] in serial order, and
// "lot" [{"serial", "recording_seed", "orifice_gradient_factor", "overlap_shift_m",
// "spring_rate_factor", "damping_factor"}].
nlohmann::ordered_json FleetTruthDocument(std::uint64_t seed, const FleetOptions& options,
                                          const std::vector<FleetValve>& lot);

// Simulates and writes every valve's recordings under directory/valves/<serial>/ (each file
// atomically). kBadInput error when a file cannot be written.
Expected<void> WriteFleetRecordings(const std::vector<FleetValve>& lot, const std::string& rig_source,
                                    const FleetOptions& options, const std::string& directory);

}  // namespace valvemap::sim
