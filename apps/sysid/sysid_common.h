// What the sysid subcommands share: reading the recordings into stage records, assembling the
// result document, the fit-quality check and number formatting for the tables.
#pragma once

#include <iosfwd>
#include <optional>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "base/error.h"
#include "common/cli.h"
#include "common/ingest_options.h"
#include "stage/gain_law.h"
#include "stage/response_fit.h"
#include "stage/stage_record.h"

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

// "1.234e+05 Pa/V": `digits` significant digits, then the unit.
std::string Format(double value, const std::string& unit, int digits = 5);

// "0.2174 s^3 + 1.821e+04 s^2 + 3.637e+06 s + 7.44e+05": coefficients in descending powers of
// `variable`, signs folded into the operators.
std::string Polynomial(const std::vector<double>& coefficients, const std::string& variable, int digits = 5);

// "1.23 +- 0.04 s (95 % CI 1.15 .. 1.31 s)": a value, its standard error and 95 % interval.
std::string WithInterval(double value, double se, double half_width_95, const std::string& unit);

// Parameter i of a response fit as a table shows it: WithInterval when the fit has its
// covariance, "0 s (on its bound: no linear interval)" for a parameter the solve left on a bound
// (ResponseFit::on_bound), the value alone otherwise.
std::string ParameterWithInterval(const ResponseFit& fit, std::size_t i, const std::string& unit);

// The gain law's line of a table: "gain law: a = ... 1/V +- ... (95 % CI ...), b = ..., dof N",
// or, not separable, its note (stage/gain_law.h) and K_p with its error and interval.
std::string GainLawLine(const GainLaw& law);

// The identifiability check of a response fit as a failed check (exit 1) when the data do not
// determine every free parameter: "the data do not determine every parameter: singular value
// ratio ... < 1e-07 along +0.71 m_kg -0.70 ..."; nullopt when they do.
std::optional<Error> Undetermined(const ResponseFit& fit);

// The standard errors' line of a table: the route, samples, residual-correlation inflation, dof.
std::string UncertaintyLine(const ResponseFit& fit);

// Delivers the document (cli::Deliver), then applies the checks: a fit that did not converge,
// or a fit % below `min_fit_pct`, is reported on stderr as a failed check (exit 1).
int DeliverChecked(const std::string& tool, const cli::OutputOptions& output, const nlohmann::ordered_json& document,
                   const std::string& table, std::ostream& out, double fit_pct, double min_fit_pct, bool converged);

}  // namespace valvemap::sysid
