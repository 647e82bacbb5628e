#include "sysid/design_command.h"

#include <iostream>
#include <memory>
#include <sstream>

#include "base/json_document.h"
#include "design/controller_document.h"
#include "stage/stage_documents.h"
#include "sysid/commands.h"
#include "sysid/sysid_common.h"

namespace valvemap {
namespace {

constexpr const char* kDesignTool = "sysid design";

std::string PolesText(const Poles& poles) {
  std::string text;
  for (const auto& p : poles) {
    if (!text.empty()) text += ", ";
    text += WithUnit(p.real(), "", 5);
    if (p.imag() != 0.0) text += (p.imag() > 0 ? " + " : " - ") + WithUnit(std::abs(p.imag()), "", 5) + "j";
  }
  return text + " rad/s";
}

std::string Table(const ControllerDesign& d) {
  std::ostringstream t;
  t << "reference plant   " << WithUnit(d.reference_plant_gain, "", 5) << " / ("
    << sysid::Polynomial(d.reference_plant.denominator, "s", 6) << ")  [m/V]"
    << (d.reference_plant_gain_given ? "" : "  (geometric mean of the corners)") << "\n";
  t << "loop gain P       " << WithUnit(d.loop_gain_V_per_m, "V/m", 5)
    << (d.loop_gain_given ? "" : "  (placing the dominant pole)") << "\n";
  t << "reference loop    poles " << PolesText(d.reference_loop_poles) << "\n";
  t << "                  dominant pole " << WithUnit(d.reference_loop_poles.front().real(), "rad/s", 5)
    << ", settling time (2 %) " << WithUnit(d.reference_loop_settling_time_s, "s", 5) << ", DC gain "
    << WithUnit(d.reference_loop.DcGain(), "", 5) << "\n";
  t << "reference model   " << WithUnit(d.reference_model.numerator[0], "", 6) << " / ("
    << sysid::Polynomial(d.reference_model.denominator, "s", 6) << ")"
    << (d.options.integrator ? "  (integrator: unit DC gain)" : "") << "\n";
  t << "                  dropped pole " << WithUnit(d.dropped_pole.real(), "rad/s", 5) << ", settling time "
    << WithUnit(d.reference_model_settling_time_s, "s", 5) << ", discretised (ZOH) at "
    << WithUnit(d.options.period_s, "s", 5) << "\n";
  t << "spool loop        P " << WithUnit(d.spool_gain_V_per_m, "V/m", 5)
    << (d.spool_gain_given ? "" : "  (largest without overshoot at every corner)");
  if (d.spool_integral_V_per_m_s > 0) t << ", I " << WithUnit(d.spool_integral_V_per_m_s, "V/(m s)", 5);
  t << ", output +-" << WithUnit(d.options.voltage_limit_V, "V", 5) << "\n";
  if (d.slew_rate_m_per_s) {
    t << "spool slew rate   " << WithUnit(*d.slew_rate_m_per_s, "m/s", 5)
      << " at the output limit (lowest supply, full primary gain)\n";
  }
  t << "corners (command -> spool through the whole controller)\n";
  for (const CornerAnalysis& c : d.corners) {
    t << "  " << c.name << ": dominant pole " << WithUnit(c.dominant_pole_rad_s, "rad/s", 5) << ", settling time "
      << WithUnit(c.settling_time_s, "s", 5) << ", steady state " << WithUnit(100.0 * c.steady_state_ratio, "%", 4)
      << " of the command\n"
      << "    spool-loop poles " << PolesText(c.spool_loop_poles) << "\n";
  }
  return t.str();
}

nlohmann::json ProvenanceOptions(const DesignCommandOptions& o) {
  nlohmann::json options = {
      {"pole_rad_s", o.design.pole_rad_s}, {"ts_s", o.design.period_s}, {"integrator", o.design.integrator}};
  if (o.design.reference_plant_gain) options["reference_plant_gain"] = *o.design.reference_plant_gain;
  if (o.design.loop_gain_V_per_m) options["loop_gain_V_per_m"] = *o.design.loop_gain_V_per_m;
  if (o.design.spool_gain_V_per_m) options["spool_gain_V_per_m"] = *o.design.spool_gain_V_per_m;
  if (!o.primary_path.empty()) options["primary"] = o.primary_path;
  return options;
}

}  // namespace

int RunDesign(const DesignCommandOptions& given, std::ostream& out) {
  DesignCommandOptions options = given;
  if (!options.primary_path.empty()) {
    std::string note;
    Expected<std::optional<double>> saturation = ReadCommandSaturation(options.primary_path, note);
    if (!saturation) return cli::ReportError(kDesignTool, saturation.error());
    if (*saturation) {
      options.design.voltage_limit_V = **saturation;  // linear up to V_s, clamped beyond (Sec. 2.2.1.5)
    } else {
      std::cerr << kDesignTool << ": warning: " << options.primary_path << ": " << note << "; output limit +-"
                << WithUnit(options.design.voltage_limit_V, "V", 5) << " kept\n";
    }
  }
  Expected<nlohmann::ordered_json> plant = ReadDocument(options.plant_path, "valve-plant", 1);
  if (!plant) return cli::ReportError(kDesignTool, plant.error());
  Expected<std::vector<DesignCorner>> corners = DesignCornersFromDocument(*plant, options.plant_path);
  if (!corners) return cli::ReportError(kDesignTool, corners.error());
  Expected<ControllerDesign> design = DesignController(*corners, options.design);
  if (!design) return cli::ReportError(kDesignTool, design.error());
  if (!design->summary.IsSolutionUsable()) {  // the job ran but its design cannot be right
    return cli::ReportError(kDesignTool, Error{Error::Kind::kCheckFailed, design->summary.message});
  }
  Expected<std::optional<double>> slew =
      SpoolSlewRate_m_per_s(*plant, options.plant_path, options.design.voltage_limit_V);
  if (!slew) return cli::ReportError(kDesignTool, slew.error());
  design->slew_rate_m_per_s = *slew;
  Expected<nlohmann::ordered_json> document = sysid::MakeDocument(
      kControllerKind, kDesignTool,
      options.primary_path.empty() ? std::vector<std::string>{options.plant_path}
                                   : std::vector<std::string>{options.plant_path, options.primary_path},
      ProvenanceOptions(options), ControllerBody(*design));
  if (!document) return cli::ReportError(kDesignTool, document.error());
  return cli::Deliver(kDesignTool, options.output, *document, Table(*design), out);
}

cli::Runner SetupDesignCommand(CLI::App& tool) {
  auto options = std::make_shared<DesignCommandOptions>();
  CLI::App* command =
      tool.add_subcommand("design", "Model-reference spool controller from the corner plants (thesis Sec. 2.3)");
  command->add_option("PLANT", options->plant_path, "Valve plant document (valvemap/valve-plant/1)")->required();
  command->add_option("--pole", options->design.pole_rad_s, "Dominant closed-loop pole of the reference loop [rad/s]")
      ->capture_default_str();
  command->add_option("--ts", options->design.period_s, "Control period [s]")->capture_default_str();
  command->add_flag("--integrator", options->design.integrator,
                    "Unit-DC-gain reference model and integral action in the spool loop");
  command->add_option("--reference-plant-gain", options->design.reference_plant_gain,
                      "Gain of the mid-range reference plant (default: geometric mean of the corners)");
  command->add_option("--loop-gain", options->design.loop_gain_V_per_m,
                      "P of the reference loop [V/m] (default: from --pole)");
  command->add_option("--spool-gain", options->design.spool_gain_V_per_m,
                      "P of the spool loop [V/m] (default: largest without overshoot at every corner)");
  command->add_option(
      "--primary", options->primary_path,
      "Primary-stage document (sysid static with ramps): its identified command saturation is the +- output limit");
  cli::AddOutputOptions(*command, options->output);
  return [options] { return RunDesign(*options, std::cout); };
}

}  // namespace valvemap
