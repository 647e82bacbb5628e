#include "stage/stage_report.h"

#include <sstream>

#include "stage/stage_table_format.h"

namespace valvemap::stage {

std::string ValidationTable(const std::vector<ValidationRun>& runs, const std::string& unit) {
  std::ostringstream table;
  for (const ValidationRun& run : runs) {
    table << "  validation " << run.record.name << ": fit " << WithUnit(run.quality.fit_pct, "%", 4) << ", RMS "
          << WithUnit(run.quality.rms, unit, 3) << "\n";
  }
  return table.str();
}

std::string PrimaryStaticTable(const std::string& tool, const PrimaryStaticFit& fit) {
  std::ostringstream table;
  table << tool << " --stage primary: K_p = a Ps + b (eq 2.17) from " << fit.runs.size() << " staircases\n";
  for (const StaticRun& run : fit.runs) {
    table << "  " << run.name << ": Ps " << WithUnit(run.supply_Pa * 1e-6, "MPa", 5) << ", " << run.levels.size()
          << " levels, K_p " << WithUnit(run.gain_Pa_per_V, "Pa/V", 5) << " +- "
          << WithUnit(run.gain_se_Pa_per_V, "Pa/V", 2) << ", bias " << WithUnit(run.bias_Pa, "Pa", 3) << ", R^2 "
          << WithUnit(run.r_squared, "", 5) << ", linear to " << WithUnit(run.linear_range_V, "V", 5)
          << (run.saturation_seen ? " (saturates beyond)" : " (no saturation seen)") << "\n";
  }
  table << "  " << GainLawLine(fit.gain_law);
  if (fit.gain_law.separable) table << "  R^2 of the law " << WithUnit(fit.gain_law.r_squared, "", 5) << "\n";
  table << "  linear range |V| <= " << WithUnit(fit.model.linear_range_V, "V", 5) << ", supply "
        << WithUnit(fit.model.supply_min_Pa * 1e-6, "MPa", 5) << " .. "
        << WithUnit(fit.model.supply_max_Pa * 1e-6, "MPa", 5) << "\n";
  table << "  command saturation: "
        << (fit.saturation.value
                ? "|V| <= " + WithUnit(*fit.saturation.value, "V", 4) + " +- " +
                      WithUnit(*fit.saturation.standard_error, "V", 2) + " (flat beyond, from the ramps)"
                : fit.saturation.note)
        << "\n";
  if (fit.hysteresis_pct) table << "  hysteresis " << WithUnit(*fit.hysteresis_pct, "% of span", 3) << "\n";
  return table.str();
}

std::string PrimaryStepTable(const std::string& tool, const PrimaryStepFit& fit, std::size_t runs, bool gain_law_held,
                             const std::vector<ValidationRun>& validation) {
  std::ostringstream table;
  const PrimaryStageModel& m = fit.model;
  table << tool << " --stage primary: dP/V = K_p / (tau s + 1), K_p = a Ps + b (eqs 2.17, 2.19), " << runs << " runs\n";
  for (std::size_t i = 0; i < fit.parameter_names.size(); ++i) {
    const double value = fit.fit.parameters[i];
    table << "  " << fit.parameter_names[i] << " = ";
    if (gain_law_held && i <= 1) {
      table << WithUnit(value, "", 5) << " (held from --gain-law)";
    } else {
      table << ParameterWithInterval(fit.fit, i, "");
    }
    table << "\n";
  }
  if (gain_law_held) {
    table << "  gain law (held): a = " << WithUnit(m.slope_per_V, "1/V", 5)
          << ", b = " << WithUnit(m.offset_Pa_per_V, "Pa/V", 5) << "\n";
  } else {
    table << "  " << GainLawLine(fit.gain_law);
  }
  table << UncertaintyLine(fit.fit);
  table << "  tau = " << WithUnit(m.tau_s, "s", 5) << " (pole " << WithUnit(-1.0 / m.tau_s, "rad/s", 5)
        << "), dead time " << WithUnit(m.delay_s, "s", 5) << "\n";
  for (std::size_t r = 0; r < fit.records.size(); ++r) {
    table << "  run " << fit.records[r].name << ": Ps " << WithUnit(fit.supply_Pa[r] * 1e-6, "MPa", 5) << ", fit "
          << WithUnit(fit.fit.per_run[r].fit_pct, "%", 4) << ", RMS " << WithUnit(fit.fit.per_run[r].rms, "Pa", 3);
    if (r < fit.mains.size()) {
      table << ", mains " << WithUnit(fit.mains[r].frequency_Hz, "Hz", 5) << " "
            << WithUnit(fit.mains[r].amplitudes.empty() ? 0.0 : fit.mains[r].amplitudes[0], "Pa", 3) << " removed";
    }
    table << "\n";
  }
  table << "  overall fit " << WithUnit(fit.fit.overall.fit_pct, "%", 4) << " (simulation, not one-step prediction), "
        << "residual " << (fit.fit.overall.residual_white ? "white" : "not white") << " (max |r_k| "
        << WithUnit(fit.fit.overall.max_autocorrelation, "", 2) << ")\n";
  table << ValidationTable(validation, "Pa");
  return table.str();
}

std::string MainStepTable(const std::string& tool, const MainStepFit& fit, const MainStepOptions& options,
                          const std::vector<ValidationRun>& validation) {
  std::ostringstream table;
  const MainStageModel& m = fit.model;
  table << tool << ": m x'' + beta x' + k x = A_p dP (eq 2.34), input "
        << (options.primary ? "command voltage through the primary stage" : "measured dP") << ", " << fit.records.size()
        << " runs fitted\n";
  const char* units[] = {"kg", "N s/m", "N/m"};
  for (std::size_t i = 0; i < fit.parameter_names.size(); ++i) {
    const std::string unit = i < 3 ? units[i] : "";
    table << "  " << fit.parameter_names[i] << " = "
          << (i < 3 && options.fixed.contains(fit.parameter_names[i])
                  ? WithUnit(fit.fit.parameters[i], unit, 5) + " (fixed)"
                  : ParameterWithInterval(fit.fit, i, unit))
          << "\n";
  }
  table << UncertaintyLine(fit.fit);
  table << "  A_p = " << WithUnit(m.pilot_area_m2, "m^2", 5) << "; poles";
  for (const auto& p : m.Poles()) table << " " << WithUnit(p.real(), "", 5) << (p.imag() != 0.0 ? "(complex)" : "");
  table << " rad/s; dominant " << WithUnit(m.DominantPole_rad_s(), "rad/s", 5) << " (tau "
        << WithUnit(-1.0 / m.DominantPole_rad_s(), "s", 5) << ")\n";
  if (m.temperature_factor) {
    const TemperatureFactor& f = *m.temperature_factor;
    table << "  K_T(T) = " << Polynomial({f.c2_per_degC2, f.c1_per_degC, f.c0}, "T")
          << " (T in degC, eq 2.28 form), valid only for " << WithUnit(f.min_degC, "degC", 5) << " .. "
          << WithUnit(f.max_degC, "degC", 5) << "\n";
  }
  for (const NoMotionRun& run : fit.no_motion) {
    table << "  no motion: " << run.name << " (command force " << WithUnit(run.command_force_N, "N", 3) << ")\n";
  }
  table << "  spool travel: "
        << (fit.spool_travel.value ? "|x| <= " + WithUnit(*fit.spool_travel.value * 1e3, "mm", 4) + " +- " +
                                         WithUnit(*fit.spool_travel.standard_error * 1e3, "mm", 2) + " (end stop held)"
                                   : fit.spool_travel.note)
        << "\n";
  if (m.stiction_force_N)
    table << "  stiction: no motion up to a command force of " << WithUnit(*m.stiction_force_N, "N", 3) << "\n";
  for (std::size_t r = 0; r < fit.records.size(); ++r) {
    table << "  run " << fit.records[r].name;
    if (r < fit.temperatures_degC.size()) table << " at " << WithUnit(fit.temperatures_degC[r], "degC", 4);
    table << ": fit " << WithUnit(fit.fit.per_run[r].fit_pct, "%", 4) << ", RMS "
          << WithUnit(fit.fit.per_run[r].rms * 1e6, "um", 3) << "\n";
  }
  table << "  overall fit " << WithUnit(fit.fit.overall.fit_pct, "%", 4)
        << " (simulation, not one-step prediction), residual "
        << (fit.fit.overall.residual_white ? "white" : "not white") << "\n";
  table << ValidationTable(validation, "m");
  return table.str();
}

std::string CornerPlantTable(const std::string& tool, const std::vector<CornerPlant>& corners) {
  std::ostringstream table;
  table << tool << " --stage valve: X/V = K_T K_p(Ps) A_p / ((tau_p s + 1)(m s^2 + beta s + k)) (eq 2.36)\n";
  for (const CornerPlant& corner : corners) {
    table << "  " << corner.name << " corner (Ps " << WithUnit(corner.supply_Pa * 1e-6, "MPa", 5) << ", "
          << WithUnit(corner.temperature_degC, "degC", 5) << ", K_T " << WithUnit(corner.temperature_factor, "", 4)
          << "): G = " << WithUnit(corner.g.numerator[0], "", 5) << " / (" << Polynomial(corner.g.denominator, "s")
          << ") m/V\n";
  }
  return table.str();
}

}  // namespace valvemap::stage
