#include "sim/fleet_lot.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>

#include "base/json_document.h"
#include "signal/noise_source.h"

namespace valvemap::sim {
namespace {

// The stream that picks the defective valves: beyond any valve's index (valves use 0..N-1).
constexpr std::uint64_t kDefectStream = std::uint64_t{1} << 40;
// Share of a lot made out of tolerance when FleetOptions::out_of_tolerance is 0.
constexpr double kDefaultDefectShare = 0.03;

std::string Serial(int index) {
  char text[16];
  std::snprintf(text, sizeof text, "SN-%04d", index + 1);
  return text;
}

// A standard normal deviate with |z| <= limit (rejection; the acceptance is >= 95 % for the
// limits used, so the loop ends after a few draws).
double TruncatedNormal(NoiseSource& noise, double limit) {
  for (;;) {
    const double z = noise.Normal();
    if (std::abs(z) <= limit) return z;
  }
}

void Apply(FleetParameter parameter, double value, Rig& rig) {
  switch (parameter) {
    case FleetParameter::kOrificeGradient:
      rig.metering_edge.notch_area_gradient_m *= value;
      rig.metering_edge.full_area_gradient_m *= value;
      return;
    case FleetParameter::kOverlap:
      rig.metering_edge.overlap_m += value;
      rig.metering_edge.notch_end_m += value;
      return;
    case FleetParameter::kSpringRate:
      rig.main_stage.spring_N_per_m *= value;
      return;
    case FleetParameter::kDamping:
      rig.main_stage.damping_Ns_per_m *= value;
      return;
  }
}

int DefectCount(const FleetOptions& options) {
  if (options.out_of_tolerance > 0) return options.out_of_tolerance;
  return std::max(1, static_cast<int>(std::lround(kDefaultDefectShare * options.valves)));
}

// The truth document's key for a drawn parameter.
const char* LotKey(FleetParameter parameter) {
  switch (parameter) {
    case FleetParameter::kOrificeGradient:
      return "orifice_gradient_factor";
    case FleetParameter::kOverlap:
      return "overlap_shift_m";
    case FleetParameter::kSpringRate:
      return "spring_rate_factor";
    case FleetParameter::kDamping:
      return "damping_factor";
  }
  return "";
}

}  // namespace

std::string ToString(FleetParameter parameter) {
  switch (parameter) {
    case FleetParameter::kOrificeGradient:
      return "orifice gradient";
    case FleetParameter::kOverlap:
      return "overlap";
    case FleetParameter::kSpringRate:
      return "spring rate";
    case FleetParameter::kDamping:
      return "damping";
  }
  return "";
}

std::vector<FleetDistribution> DefaultFleetDistributions() {
  return {{FleetParameter::kOrificeGradient, 1.0, 0.02, 2.0, 0.15, "1"},
          {FleetParameter::kOverlap, 0.0, 0.02e-3, 2.0, 0.2e-3, "m"},
          {FleetParameter::kSpringRate, 1.0, 0.02, 2.0, 0.25, "1"},
          {FleetParameter::kDamping, 1.0, 0.03, 2.0, 0.40, "1"}};
}

Expected<void> FleetOptions::Validate() const {
  if (valves < 1 || valves > 9999)
    return UsageError("--valves: expected 1 to 9999 valves, got " + std::to_string(valves));
  if (out_of_tolerance < 0 || DefectCount(*this) > valves) {
    return UsageError("--out-of-tolerance: expected 0 to " + std::to_string(valves) + " valves, got " +
                      std::to_string(out_of_tolerance));
  }
  if (distributions.empty()) return UsageError("fleet: expected at least one distribution");
  for (const FleetDistribution& d : distributions) {
    if (!(d.sd >= 0.0) || !(d.truncation_sd > 0.0) || !(d.defect > d.sd * d.truncation_sd)) {
      return UsageError("fleet: the " + ToString(d.parameter) +
                        " defect must lie beyond the truncated spread (defect > sd x truncation_sd)");
    }
  }
  if (auto ok = static_flow.Validate(); !ok) return ok;
  return main_step.Validate();
}

Expected<std::vector<FleetValve>> DrawFleet(const Rig& base, std::uint64_t seed, const FleetOptions& options) {
  if (auto ok = options.Validate(); !ok) return std::unexpected(ok.error());
  std::vector<FleetValve> lot(static_cast<std::size_t>(options.valves));
  for (std::size_t i = 0; i < lot.size(); ++i) {
    NoiseSource noise(seed, i);
    FleetValve& valve = lot[i];
    valve.serial = Serial(static_cast<int>(i));
    valve.recording_seed = static_cast<std::uint64_t>(std::ldexp(noise.Uniform(), 53));
    for (const FleetDistribution& d : options.distributions) {
      valve.drawn.push_back(d.nominal + d.sd * TruncatedNormal(noise, d.truncation_sd));
    }
  }
  // Defective valves: a partial Fisher-Yates shuffle picks them; the parameter cycles through
  // the distributions so that every kind of defect is in the lot when there are enough.
  std::vector<std::size_t> order(lot.size());
  for (std::size_t i = 0; i < order.size(); ++i) order[i] = i;
  NoiseSource pick(seed, kDefectStream);
  const int defects = DefectCount(options);
  for (int k = 0; k < defects; ++k) {
    const std::size_t remaining = order.size() - static_cast<std::size_t>(k);
    const std::size_t j =
        static_cast<std::size_t>(k) +
        std::min(remaining - 1, static_cast<std::size_t>(pick.Uniform() * static_cast<double>(remaining)));
    std::swap(order[static_cast<std::size_t>(k)], order[j]);
    FleetValve& valve = lot[order[static_cast<std::size_t>(k)]];
    valve.defect = k % static_cast<int>(options.distributions.size());
    const FleetDistribution& d = options.distributions[static_cast<std::size_t>(valve.defect)];
    valve.drawn[static_cast<std::size_t>(valve.defect)] = d.nominal + (pick.Uniform() < 0.5 ? -d.defect : d.defect);
  }
  for (FleetValve& valve : lot) {
    valve.rig = base;
    for (std::size_t p = 0; p < options.distributions.size(); ++p) {
      Apply(options.distributions[p].parameter, valve.drawn[p], valve.rig);
    }
    if (auto ok = valve.rig.Validate(); !ok) return std::unexpected(ok.error());
  }
  return lot;
}

nlohmann::ordered_json FleetTruthDocument(std::uint64_t seed, const FleetOptions& options,
                                          const std::vector<FleetValve>& lot) {
  using Json = nlohmann::ordered_json;
  Json document;
  document["schema"] = SchemaName("fleet-truth", 1);
  document["seed"] = seed;
  document["valves"] = lot.size();
  Json distributions = Json::array();
  for (const FleetDistribution& d : options.distributions) {
    distributions.push_back({{"parameter", ToString(d.parameter)},
                             {"nominal", d.nominal},
                             {"sd", d.sd},
                             {"truncation_sd", d.truncation_sd},
                             {"defect", d.defect},
                             {"unit", d.unit}});
  }
  document["distributions"] = std::move(distributions);
  Json rejected = Json::array();
  Json valves = Json::array();
  for (const FleetValve& valve : lot) {
    Json entry{{"serial", valve.serial}, {"recording_seed", valve.recording_seed}};
    for (std::size_t p = 0; p < options.distributions.size(); ++p) {
      entry[LotKey(options.distributions[p].parameter)] = valve.drawn[p];
    }
    valves.push_back(std::move(entry));
    if (valve.defect < 0) continue;
    const FleetDistribution& d = options.distributions[static_cast<std::size_t>(valve.defect)];
    rejected.push_back({{"serial", valve.serial},
                        {"parameter", ToString(d.parameter)},
                        {"value", valve.drawn[static_cast<std::size_t>(valve.defect)]},
                        {"unit", d.unit}});
  }
  document["out_of_tolerance"] = std::move(rejected);
  document["lot"] = std::move(valves);
  return document;
}

Expected<void> WriteFleetRecordings(const std::vector<FleetValve>& lot, const std::string& rig_source,
                                    const FleetOptions& options, const std::string& directory) {
  for (const FleetValve& valve : lot) {
    const SimulationSetup setup{valve.rig, rig_source, valve.recording_seed};
    const std::string folder = (std::filesystem::path(directory) / "valves" / valve.serial).string();
    for (const auto& simulate :
         {+[](const SimulationSetup&s, const FleetOptions&o) { return SimulateStaticFlow(s, o.static_flow); },
          +[](const SimulationSetup&s, const FleetOptions&o) { return SimulateMainStep(s, o.main_step); }}) {
      Expected<std::vector<SimulatedRun>> runs = simulate(setup, options);
      if (!runs) return std::unexpected(runs.error());
      if (auto written = WriteRuns(*runs, folder); !written) return std::unexpected(written.error());
    }
  }
  return {};
}

}  // namespace valvemap::sim
