#include "sysid/sysid_common.h"

#include <cmath>
#include <cstdio>
#include <iostream>

#include "base/json_document.h"
#include "base/provenance.h"

namespace valvemap::sysid {

Expected<std::vector<StageRecord>> ReadStageRecords(const std::string& tool, const std::vector<std::string>& files,
                                                    const cli::IngestOptions& ingest, const RecordColumns& columns,
                                                    std::ostream& warnings) {
  Expected<ReadOptions> read = ingest.ToReadOptions();
  if (!read) return std::unexpected(read.error());
  Expected<std::vector<Recording>> recordings = cli::ReadRecordings(tool, files, *read, warnings);
  if (!recordings) return std::unexpected(recordings.error());
  std::vector<StageRecord> records;
  for (const Recording& recording : *recordings) {
    Expected<StageRecord> record = ToStageRecord(recording, columns);
    if (!record) return std::unexpected(record.error());
    records.push_back(std::move(*record));
  }
  return records;
}

Expected<nlohmann::ordered_json> MakeDocument(const std::string& kind, const std::string& tool,
                                              const std::vector<std::string>& inputs, const nlohmann::json& options,
                                              const nlohmann::ordered_json& body) {
  Expected<nlohmann::json> provenance = MakeProvenance(tool, inputs, options);
  if (!provenance) return std::unexpected(provenance.error());
  nlohmann::ordered_json document;
  document["schema"] = SchemaName(kind, 1);
  document["provenance"] = *provenance;
  for (const auto& [key, value] : body.items()) document[key] = value;
  return document;
}

void AddDocumentOptions(CLI::App& command, cli::OutputOptions& options) {
  command.add_flag("--json", options.json, "Print the result as JSON on stdout");
  command.add_option("-o,--document", options.output_path, "Write the result document (JSON) to this file, atomically");
}

std::string Format(double value, const std::string& unit, int digits) {
  char text[64];
  std::snprintf(text, sizeof text, "%.*g", digits, value);
  return unit.empty() || unit == "1" ? std::string(text) : std::string(text) + " " + unit;
}

std::string WithInterval(double value, double se, double half_width_95, const std::string& unit) {
  return Format(value, unit) + " +- " + Format(se, unit, 2) + " (95 % CI " + Format(value - half_width_95, "", 4) + " .. " +
         Format(value + half_width_95, unit, 4) + ")";
}

std::string ParameterWithInterval(const ResponseFit& fit, std::size_t i, const std::string& unit) {
  const double value = fit.parameters[i];
  if (fit.on_bound[i]) return Format(value, unit) + " (on its bound: no linear interval)";
  if (!fit.uncertainty) return Format(value, unit);
  return WithInterval(value, fit.uncertainty->standard_errors[i], fit.uncertainty->half_width_95[i], unit);
}

std::string GainLawLine(const GainLaw& law) {
  if (!law.separable) {
    return law.note + "\n  K_p = " + WithInterval(law.gain_Pa_per_V, law.gain_se_Pa_per_V, law.gain_half_width_95_Pa_per_V, "Pa/V") +
           ", dof " + Format(law.dof, "", 4) + "\n";
  }
  return "gain law: a = " + WithInterval(law.slope_per_V, law.slope_se_per_V, law.slope_half_width_95_per_V, "1/V") +
         ", b = " + WithInterval(law.offset_Pa_per_V, law.offset_se_Pa_per_V, law.offset_half_width_95_Pa_per_V, "Pa/V") +
         ", dof " + Format(law.dof, "", 4) + "\n";
}

std::optional<Error> Undetermined(const ResponseFit& fit) {
  if (fit.identifiability.identifiable) return std::nullopt;
  char ratio[32];
  std::snprintf(ratio, sizeof ratio, "%.3g < %.3g", fit.identifiability.reciprocal_condition, kMinReciprocalCondition);
  return Error{Error::Kind::kCheckFailed, std::string("check failed: the data do not determine every parameter: singular value ratio ") +
                                              ratio + " along " + fit.identifiability.unidentifiable};
}

std::string UncertaintyLine(const ResponseFit& fit) {
  if (!fit.uncertainty) return "  standard errors: none (the covariance could not be formed)\n";
  const ParameterCovariance& u = *fit.uncertainty;
  std::string line = "  standard errors: whitened Gauss-Newton covariance, " + Format(u.samples, "samples", 6) + ", dof " +
                     Format(u.dof, "", 5);
  if (u.variance_inflation > 1.0) {
    line += "; residuals correlated: variance x " + Format(u.variance_inflation, "", 3) + " (effective sample size " +
            Format(u.effective_samples, "", 5) + ")";
  }
  return line + "\n";
}

std::string Polynomial(const std::vector<double>& coefficients, const std::string& variable, int digits) {
  std::string text;
  for (std::size_t i = 0; i < coefficients.size(); ++i) {
    const double c = coefficients[i];
    const std::size_t power = coefficients.size() - 1 - i;
    text += i == 0 ? (c < 0 ? "-" : "") : (c < 0 ? " - " : " + ");
    text += Format(std::abs(c), "", digits);
    if (power > 0) text += " " + variable + (power > 1 ? "^" + std::to_string(power) : "");
  }
  return text;
}

int DeliverChecked(const std::string& tool, const cli::OutputOptions& output, const nlohmann::ordered_json& document,
                   const std::string& table, std::ostream& out, double fit_pct, double min_fit_pct, bool converged) {
  if (const int code = cli::Deliver(tool, output, document, table, out); code != 0) return code;
  if (!converged) {
    return cli::ReportError(tool, {Error::Kind::kCheckFailed, "check failed: the solver did not converge (see fit.solver)"});
  }
  if (fit_pct < min_fit_pct) {
    return cli::ReportError(tool, {Error::Kind::kCheckFailed, "check failed: fit " + Format(fit_pct, "%", 4) +
                                                                  " is below --min-fit " + Format(min_fit_pct, "%", 4)});
  }
  return 0;
}

}  // namespace valvemap::sysid
