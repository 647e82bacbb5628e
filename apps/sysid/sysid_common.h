// What the sysid subcommands share: reading the recordings into stage records, assembling the
// result document and the fit-quality check; the tables' number formatting is lib/stage's (stage_table_format.h).
#pragma once

#include <iosfwd>
#include <nlohmann/json.hpp>
#include <optional>
#include <string>
#include <vector>

#include "base/error.h"
#include "common/cli.h"
#include "common/ingest_options.h"
#include "stage/response_fit.h"
#include "stage/stage_record.h"
#include "stage/stage_table_format.h"

namespace valvemap::sysid {

// Reads `files` (ingestion flags, warnings on `warnings`) and extracts `columns` from each.
Expected<std::vector<StageRecord>> ReadStageRecords(const std::string& tool, const std::vector<std::string>& files,
                                                    const cli::IngestOptions& ingest, const RecordColumns& columns,
                                                    std::ostream& warnings);

// {"schema": valvemap/<kind>/1, "provenance": ..., then the fields of `body`}.
Expected<nlohmann::ordered_json> MakeDocument(const std::string& kind, const std::string& tool,
                                              const std::vector<std::string>& inputs, const nlohmann::json& options,
                                              const nlohmann::ordered_json& body);

// --json and -o FILE. The sysid commands name their output COLUMN --output (the sysid acceptance:
// `sysid fit run.csv --input u --output p`), so the document file is -o/--document here instead
// of cli::AddOutputOptions' -o/--output.
void AddDocumentOptions(CLI::App& command, cli::OutputOptions& options);

// The stage tables' number formatting (stage/stage_table_format.h), as every sysid table prints.
using stage::GainLawLine;
using stage::ParameterWithInterval;
using stage::Polynomial;
using stage::UncertaintyLine;
using stage::WithInterval;

// The identifiability check of a response fit as a failed check (exit 1) when the data do not
// determine every free parameter: "the data do not determine every parameter: singular value
// ratio ... < 1e-07 along +0.71 m_kg -0.70 ..."; nullopt when they do.
std::optional<Error> Undetermined(const ResponseFit& fit);

// Delivers the document (cli::Deliver), then applies the checks: a fit that did not converge,
// or a fit % below `min_fit_pct`, is reported on stderr as a failed check (exit 1).
int DeliverChecked(const std::string& tool, const cli::OutputOptions& output, const nlohmann::ordered_json& document,
                   const std::string& table, std::ostream& out, double fit_pct, double min_fit_pct, bool converged);

}  // namespace valvemap::sysid
