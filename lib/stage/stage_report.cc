#include "stage/stage_report.h"

#include <sstream>

#include "stage/stage_table_format.h"

namespace valvemap::stage {

std::string ValidationTable(const std::vector<ValidationRun>& runs, const std::string& unit) {
  std::ostringstream table;
  for (const ValidationRun& run : runs) {
    table << "  validation " << run.record.name << ": fit " << Format(run.quality.fit_pct, "%", 4) << ", RMS "
          << Format(run.quality.rms, unit, 3) << "\n";
  }
  return table.str();
}

std::string PrimaryStaticTable(const std::string& tool, const PrimaryStaticFit& fit) {
  std::ostringstream table;
  table << tool << " --stage primary: K_p = a Ps + b (eq 2.17) from " << fit.runs.size() << " staircases\n";
  for (const StaticRun& run : fit.runs) {
    table << "  " << run.name << ": Ps " << Format(run.supply_Pa * 1e-6, "MPa") << ", " << run.levels.size()
          << " levels, K_p " << Format(run.gain_Pa_per_V, "Pa/V") << " +- " << Format(run.gain_se_Pa_per_V, "Pa/V", 2)
          << ", bias " << Format(run.bias_Pa, "Pa", 3) << ", R^2 " << Format(run.r_squared, "", 5) << ", linear to "
          << Format(run.linear_range_V, "V") << (run.saturation_seen ? " (saturates beyond)" : " (no saturation seen)") << "\n";
  }
  table << "  " << GainLawLine(fit.gain_law);
  if (fit.gain_law.separable) table << "  R^2 of the law " << Format(fit.gain_law.r_squared, "", 5) << "\n";
  table << "  linear range |V| <= " << Format(fit.model.linear_range_V, "V") << ", supply "
        << Format(fit.model.supply_min_Pa * 1e-6, "MPa") << " .. " << Format(fit.model.supply_max_Pa * 1e-6, "MPa") << "\n";
  table << "  command saturation: " << (fit.saturation.value ? "|V| <= " + Format(*fit.saturation.value, "V", 4) + " +- " +
                                              Format(*fit.saturation.standard_error, "V", 2) + " (flat beyond, from the ramps)"
                                        : fit.saturation.note) << "\n";
  if (fit.hysteresis_pct) table << "  hysteresis " << Format(*fit.hysteresis_pct, "% of span", 3) << "\n";
  return table.str();
}

std::string PrimaryStepTable(const std::string& tool, const PrimaryStepFit& fit, std::size_t runs, bool gain_law_held,
                             const std::vector<ValidationRun>& validation) {
  std::ostringstream table;
  const PrimaryStageModel& m = fit.model;
  table << tool << " --stage primary: dP/V = K_p / (tau s + 1), K_p = a Ps + b (eqs 2.17, 2.19), " << runs
        << " runs\n";
  for (std::size_t i = 0; i < fit.parameter_names.size(); ++i) {
    const double value = fit.fit.parameters[i];
    table << "  " << fit.parameter_names[i] << " = ";
    if (gain_law_held && i <= 1) {
      table << Format(value, "") << " (held from --gain-law)";
    } else {
      table << ParameterWithInterval(fit.fit, i, "");
    }
    table << "\n";
  }
  if (gain_law_held) {
    table << "  gain law (held): a = " << Format(m.slope_per_V, "1/V") << ", b = " << Format(m.offset_Pa_per_V, "Pa/V") << "\n";
  } else {
    table << "  " << GainLawLine(fit.gain_law);
  }
  table << UncertaintyLine(fit.fit);
  table << "  tau = " << Format(m.tau_s, "s") << " (pole " << Format(-1.0 / m.tau_s, "rad/s") << "), dead time "
        << Format(m.delay_s, "s") << "\n";
  for (std::size_t r = 0; r < fit.records.size(); ++r) {
    table << "  run " << fit.records[r].name << ": Ps " << Format(fit.supply_Pa[r] * 1e-6, "MPa") << ", fit "
          << Format(fit.fit.per_run[r].fit_pct, "%", 4) << ", RMS " << Format(fit.fit.per_run[r].rms, "Pa", 3);
    if (r < fit.mains.size()) {
      table << ", mains " << Format(fit.mains[r].frequency_Hz, "Hz") << " "
            << Format(fit.mains[r].amplitudes.empty() ? 0.0 : fit.mains[r].amplitudes[0], "Pa", 3) << " removed";
    }
    table << "\n";
  }
  table << "  overall fit " << Format(fit.fit.overall.fit_pct, "%", 4) << " (simulation, not one-step prediction), "
        << "residual " << (fit.fit.overall.residual_white ? "white" : "not white") << " (max |r_k| "
        << Format(fit.fit.overall.max_autocorrelation, "", 2) << ")\n";
  table << ValidationTable(validation, "Pa");
  return table.str();
}

std::string MainStepTable(const std::string& tool, const MainStepFit& fit, const MainStepOptions& options,
                          const std::vector<ValidationRun>& validation) {
  std::ostringstream table;
  const MainStageModel& m = fit.model;
  table << tool << ": m x'' + beta x' + k x = A_p dP (eq 2.34), input "
        << (options.primary ? "command voltage through the primary stage" : "measured dP") << ", "
        << fit.records.size() << " runs fitted\n";
  const char* units[] = {"kg", "N s/m", "N/m"};
  for (std::size_t i = 0; i < fit.parameter_names.size(); ++i) {
    const std::string unit = i < 3 ? units[i] : "";
    table << "  " << fit.parameter_names[i] << " = "
          << (i < 3 && options.fixed.contains(fit.parameter_names[i])
                  ? Format(fit.fit.parameters[i], unit) + " (fixed)"
                  : ParameterWithInterval(fit.fit, i, unit))
          << "\n";
  }
  table << UncertaintyLine(fit.fit);
  table << "  A_p = " << Format(m.pilot_area_m2, "m^2") << "; poles";
  for (const auto& p : m.Poles()) table << " " << Format(p.real(), "") << (p.imag() != 0.0 ? "(complex)" : "");
  table << " rad/s; dominant " << Format(m.DominantPole_rad_s(), "rad/s") << " (tau " << Format(-1.0 / m.DominantPole_rad_s(), "s") << ")\n";
  if (m.temperature_factor) {
    const TemperatureFactor& f = *m.temperature_factor;
    table << "  K_T(T) = " << Polynomial({f.c2_per_degC2, f.c1_per_degC, f.c0}, "T")
          << " (T in degC, eq 2.28 form), valid only for " << Format(f.min_degC, "degC") << " .. "
          << Format(f.max_degC, "degC") << "\n";
  }
  for (const NoMotionRun& run : fit.no_motion) {
    table << "  no motion: " << run.name << " (command force " << Format(run.command_force_N, "N", 3) << ")\n";
  }
  table << "  spool travel: " << (fit.spool_travel.value ? "|x| <= " + Format(*fit.spool_travel.value * 1e3, "mm", 4) + " +- " +
                                         Format(*fit.spool_travel.standard_error * 1e3, "mm", 2) + " (end stop held)"
                                   : fit.spool_travel.note) << "\n";
  if (m.stiction_force_N) table << "  stiction: no motion up to a command force of " << Format(*m.stiction_force_N, "N", 3) << "\n";
  for (std::size_t r = 0; r < fit.records.size(); ++r) {
    table << "  run " << fit.records[r].name;
    if (r < fit.temperatures_degC.size()) table << " at " << Format(fit.temperatures_degC[r], "degC", 4);
    table << ": fit " << Format(fit.fit.per_run[r].fit_pct, "%", 4) << ", RMS "
          << Format(fit.fit.per_run[r].rms * 1e6, "um", 3) << "\n";
  }
  table << "  overall fit " << Format(fit.fit.overall.fit_pct, "%", 4) << " (simulation, not one-step prediction), residual "
        << (fit.fit.overall.residual_white ? "white" : "not white") << "\n";
  table << ValidationTable(validation, "m");
  return table.str();
}

std::string CornerPlantTable(const std::string& tool, const std::vector<CornerPlant>& corners) {
  std::ostringstream table;
  table << tool << " --stage valve: X/V = K_T K_p(Ps) A_p / ((tau_p s + 1)(m s^2 + beta s + k)) (eq 2.36)\n";
  for (const CornerPlant& corner : corners) {
    table << "  " << corner.name << " corner (Ps " << Format(corner.supply_Pa * 1e-6, "MPa") << ", "
          << Format(corner.temperature_degC, "degC") << ", K_T " << Format(corner.temperature_factor, "", 4) << "): G = "
          << Format(corner.g.numerator[0], "") << " / (" << Polynomial(corner.g.denominator, "s") << ") m/V\n";
  }
  return table.str();
}

}  // namespace valvemap::stage
