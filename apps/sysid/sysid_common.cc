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

std::optional<Error> Undetermined(const ResponseFit& fit) {
  if (fit.identifiability.identifiable) return std::nullopt;
  char ratio[32];
  std::snprintf(ratio, sizeof ratio, "%.3g < %.3g", fit.identifiability.reciprocal_condition, kMinReciprocalCondition);
  return Error{Error::Kind::kCheckFailed,
               std::string("check failed: the data do not determine every parameter: singular value ratio ") + ratio +
                   " along " + fit.identifiability.unidentifiable};
}

int DeliverChecked(const std::string& tool, const cli::OutputOptions& output, const nlohmann::ordered_json& document,
                   const std::string& table, std::ostream& out, double fit_pct, double min_fit_pct, bool converged) {
  if (const int code = cli::Deliver(tool, output, document, table, out); code != 0) return code;
  if (!converged) {
    return cli::ReportError(tool,
                            {Error::Kind::kCheckFailed, "check failed: the solver did not converge (see fit.solver)"});
  }
  if (fit_pct < min_fit_pct) {
    return cli::ReportError(
        tool, {Error::Kind::kCheckFailed, "check failed: fit " + WithUnit(fit_pct, "%", 4) + " is below --min-fit " +
                                              WithUnit(min_fit_pct, "%", 4)});
  }
  return 0;
}

}  // namespace valvemap::sysid
