#include "valvemap/invert_command.h"

#include <cstdio>
#include <iostream>
#include <memory>

#include "base/json_document.h"
#include "base/provenance.h"
#include "log/units.h"
#include "orifice/map_uncertainty.h"
#include "orifice/orifice_model_file.h"
#include "orifice/spool_from_flow.h"
#include "runtime/types.h"
#include "valvemap/commands.h"

namespace valvemap {
namespace {

constexpr const char* kInvertTool = "valvemap invert";

Expected<double> ToSi(double value, const std::string& unit_text, Quantity quantity, const std::string& flag) {
  Expected<Unit> unit = ParseUnit(unit_text);
  if (!unit) return UsageError(flag + ": " + unit.error().message);
  if (unit->quantity != quantity) return UsageError(flag + ": \"" + unit_text + "\" is not a unit of this quantity");
  return unit->ToSi(value);
}

}  // namespace

int RunInvert(const InvertCommandOptions& command, std::ostream& out) {
  Expected<double> q = ToSi(command.q, command.q_unit, Quantity::kFlow, "--q-unit");
  if (!q) return cli::ReportError(kInvertTool, q.error());
  Expected<double> dp = ToSi(command.dp, command.dp_unit, Quantity::kPressure, "--dp-unit");
  if (!dp) return cli::ReportError(kInvertTool, dp.error());
  Expected<OrificeModelFile> model = ReadOrificeModel(command.model_path);
  if (!model) return cli::ReportError(kInvertTool, model.error());
  Expected<SpoolFromFlow> x = SolveSpoolFromFlow(model->model, *q, *dp);
  if (!x) return cli::ReportError(kInvertTool, x.error());

  nlohmann::ordered_json document;
  document["schema"] = SchemaName("inverse", 1);
  document["x_m"] = x->x_m;
  document["spool_m"] = x->spool_m;
  document["branch"] = ToString(model->model.branch);
  document["q_m3_per_s"] = *q;
  document["dp_Pa"] = *dp;
  document["q_check_m3_per_s"] = x->q_check_m3_per_s;
  document["status"] = x->status;
  document["flags"] = x->flags;
  document["iterations"] = x->iterations;
  document["solver"] = "vm_spool_from_flow (lib/runtime)";
  Expected<std::optional<Matrix6>> covariance = ModelCovariance(*model, command.model_path);
  if (!covariance) return cli::ReportError(kInvertTool, covariance.error());
  std::optional<double> band;
  if (*covariance) band = SpoolHalfWidth95(model->model, **covariance, x->x_m, *dp);
  // The opening's 95 % confidence interval from the map's coefficient covariance
  // (orifice/map_uncertainty.h); null without a covariance or a local inverse.
  document["x_half_width_95_m"] = band ? nlohmann::json(*band) : nlohmann::json();
  Expected<nlohmann::json> provenance =
      MakeProvenance(kInvertTool, {command.model_path},
                     {{"q", command.q}, {"q_unit", command.q_unit}, {"dp", command.dp}, {"dp_unit", command.dp_unit}});
  if (!provenance) return cli::ReportError(kInvertTool, provenance.error());
  document["provenance"] = *provenance;

  char band_text[96] = "no coefficient covariance in the model";
  if (band) std::snprintf(band_text, sizeof band_text, "+- %.3g mm (95 %%, map coefficients)", *band * 1e3);
  char table[640];
  std::snprintf(table, sizeof table,
                "spool x = %.6g mm (%.6e m, %s branch) for Q = %.6g m^3/s at dP = %.6g MPa, %s\n"
                "check: eq 3.8 at x gives Q = %.6g m^3/s; %d iterations; flags: %s\n",
                x->spool_m * 1e3, x->spool_m, ToString(model->model.branch).c_str(), *q, *dp * 1e-6, band_text,
                x->q_check_m3_per_s, static_cast<int>(x->iterations), x->flags.empty() ? "none" : x->flags.c_str());
  if (const int delivered = cli::Deliver(kInvertTool, command.output, document, table, out); delivered != 0) {
    return delivered;
  }
  if (x->status & VM_STATUS_CLAMPED) {
    return cli::ReportError(kInvertTool,
                            CheckFailed("the desired flow needs more than the largest fitted opening " +
                                        std::to_string(model->model.domain.x_max_m * 1e3) + " mm (clamped)")
                                .error());
  }
  return static_cast<int>(ExitCode::kOk);
}

cli::Runner SetupInvertCommand(CLI::App& tool) {
  auto options = std::make_shared<InvertCommandOptions>();
  CLI::App* command =
      tool.add_subcommand("invert", "Spool position for a desired flow at a pressure drop (inverse map, eq 5.4)");
  command->add_option("MODEL", options->model_path, "Valve-map document (valvemap fit -o)")->required();
  command->add_option("--q", options->q, "Desired flow (in --q-unit)")->required();
  command->add_option("--dp", options->dp, "Pressure drop (in --dp-unit)")->required();
  command->add_option("--q-unit", options->q_unit, "Unit of --q")->capture_default_str();
  command->add_option("--dp-unit", options->dp_unit, "Unit of --dp")->capture_default_str();
  cli::AddOutputOptions(*command, options->output);
  return [options]() { return RunInvert(*options, std::cout); };
}

}  // namespace valvemap
