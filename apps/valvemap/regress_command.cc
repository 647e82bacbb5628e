#include "valvemap/regress_command.h"

#include <filesystem>
#include <iostream>
#include <memory>
#include <thread>

#include "base/atomic_file.h"
#include "base/json_document.h"
#include "base/provenance.h"
#include "base/tools_directory.h"
#include "regress/fleet_summary.h"
#include "regress/manifest_template.h"
#include "regress/manifest_update.h"
#include "regress/regress_record.h"
#include "regress/regress_report.h"
#include "regress/shard_merge.h"
#include "valvemap/commands.h"

namespace valvemap {
namespace {

constexpr const char* kRegressTool = "valvemap regress";

// What a run and a merge deliver alike: the JUnit file, the document (with the summary when
// asked) and the table, then the exit code of the verdicts.
int DeliverResult(const RegressCommandOptions& options, const regress::Manifest& manifest, const regress::Shard& shard,
                  const regress::RegressionResult& run, nlohmann::ordered_json document, std::ostream& out) {
  if (!options.junit_path.empty()) {
    if (Expected<void> written = WriteFileAtomically(options.junit_path, regress::JUnitXml(manifest, run)); !written) {
      return cli::ReportError(kRegressTool, written.error());
    }
  }
  std::string table = regress::RegressionTable(manifest, shard, run);
  if (options.summary) {
    const regress::FleetSummary summary = regress::SummarizeFleet(run);
    table += regress::FleetSummaryText(summary);
    document["summary"] = regress::FleetSummaryJson(summary);
  }
  const int delivered = cli::Deliver(kRegressTool, options.output, document, table, out);
  if (delivered != 0) return delivered;
  return static_cast<int>(run.failed() == 0 ? ExitCode::kOk : ExitCode::kCheckFailed);
}

int RunMerge(const RegressCommandOptions& options, std::ostream& out) {
  if (!options.manifest_path.empty() || options.update || options.list || !options.cases.empty()) {
    return cli::ReportError(
        kRegressTool,
        UsageError("--merge takes shard documents only (no MANIFEST, --update, --list or --case)").error());
  }
  std::vector<regress::ShardDocument> shards;
  for (const std::string& path : options.merge) {
    Expected<nlohmann::ordered_json> document = ReadDocument(path, regress::kRegressKind, regress::kRegressVersion);
    if (!document) return cli::ReportError(kRegressTool, document.error());
    shards.push_back({path, std::move(*document)});
  }
  Expected<nlohmann::ordered_json> merged = regress::MergeShardDocuments(shards);
  if (!merged) return cli::ReportError(kRegressTool, merged.error());
  Expected<std::unique_ptr<regress::RegressionRecord>> record = regress::ReadRegressionRecord(*merged, "--merge");
  if (!record) return cli::ReportError(kRegressTool, record.error());
  Expected<nlohmann::json> provenance = MakeProvenance(kRegressTool, options.merge, {{"merge", options.merge}});
  if (!provenance) return cli::ReportError(kRegressTool, provenance.error());
  (*merged)["provenance"] = *provenance;
  const regress::RegressionRecord& r = **record;
  return DeliverResult(options, r.manifest, r.shard, r.run, std::move(*merged), out);
}

}  // namespace

int RunRegress(const RegressCommandOptions& options, std::ostream& out) {
  if (!options.merge.empty()) return RunMerge(options, out);
  if (options.manifest_path.empty()) {
    return cli::ReportError(kRegressTool, UsageError("expected a MANIFEST, or --merge SHARD.json...").error());
  }
  Expected<regress::Manifest> manifest = regress::ReadManifest(options.manifest_path);
  if (!manifest) return cli::ReportError(kRegressTool, manifest.error());
  const std::string data_dir =
      std::filesystem::absolute(options.data_dir.empty() ? manifest->directory : options.data_dir)
          .lexically_normal()
          .string();
  if (Expected<void> expanded = regress::ExpandTemplates(*manifest, data_dir); !expanded) {
    return cli::ReportError(kRegressTool, expanded.error());
  }
  Expected<regress::Shard> shard = regress::ParseShard(options.shard);
  if (!shard) return cli::ReportError(kRegressTool, shard.error());
  regress::RegressionOptions run_options;
  run_options.tools_dir = options.tools_dir.empty() ? ToolsDirectory() : options.tools_dir;
  run_options.data_dir = options.data_dir;
  run_options.work_dir = options.work_dir;
  run_options.jobs =
      options.jobs != 0 ? options.jobs : static_cast<int>(std::max(1u, std::thread::hardware_concurrency()));
  run_options.shard = *shard;
  run_options.cases = options.cases;
  if (options.list) {
    if (Expected<void> valid = run_options.Validate(*manifest); !valid)
      return cli::ReportError(kRegressTool, valid.error());
    out << regress::CaseList(regress::SelectCases(*manifest, run_options));
    return static_cast<int>(ExitCode::kOk);
  }
  Expected<regress::RegressionResult> run = regress::RunRegression(*manifest, run_options, std::cerr);
  if (!run) return cli::ReportError(kRegressTool, run.error());

  if (options.update) {
    if (!options.junit_path.empty()) {
      if (Expected<void> written = WriteFileAtomically(options.junit_path, regress::JUnitXml(*manifest, *run));
          !written) {
        return cli::ReportError(kRegressTool, written.error());
      }
    }
    const regress::ManifestUpdate update = regress::UpdateExpectations(*manifest, *run);
    for (const auto& [path, text] : update.files) {
      if (Expected<void> written = WriteFileAtomically(path, text); !written)
        return cli::ReportError(kRegressTool, written.error());
    }
    if (update.text != manifest->text) {
      if (Expected<void> written = WriteFileAtomically(options.manifest_path, update.text); !written) {
        return cli::ReportError(kRegressTool, written.error());
      }
    }
    out << options.manifest_path << ": " << update.changes.size() << " expected value(s) updated\n";
    for (const std::string& change : update.changes) out << "  " << change << "\n";
    for (const std::string& skipped : update.skipped) std::cerr << kRegressTool << ": not updated: " << skipped << "\n";
    return static_cast<int>(update.skipped.empty() ? ExitCode::kOk : ExitCode::kCheckFailed);
  }

  nlohmann::ordered_json document = regress::RegressionDocument(*manifest, *shard, *run);
  Expected<nlohmann::json> provenance =
      MakeProvenance(kRegressTool, {options.manifest_path},
                     {{"shard", options.shard}, {"cases", options.cases}, {"data", options.data_dir}});
  if (!provenance) return cli::ReportError(kRegressTool, provenance.error());
  document["provenance"] = *provenance;
  return DeliverResult(options, *manifest, *shard, *run, std::move(document), out);
}

cli::Runner SetupRegressCommand(CLI::App& tool) {
  auto options = std::make_shared<RegressCommandOptions>();
  CLI::App* command =
      tool.add_subcommand("regress", "Batch regression: run a manifest of cases, check figures against expectations");
  command->add_option("MANIFEST", options->manifest_path, "Regression manifest (TOML, e.g. data/regress.toml)");
  command->add_option("-j,--jobs", options->jobs, "Cases run at once (default: one per hardware thread)")
      ->check(CLI::Range(0, 1024));
  command->add_option("--shard", options->shard, "Run shard I of N (I/N, I 0-based; cases by name hash)")
      ->capture_default_str();
  command->add_option("--merge", options->merge,
                      "Combine the documents of the shards of one run (-o of each --shard I/N) into the "
                      "result of one run: the table, -o, --junit and the exit code (no MANIFEST)");
  command->add_flag("--summary", options->summary,
                    "After the table: per figure min, median, max and the worst 5 cases, then the rejected "
                    "cases with their failing figures (also in the document as \"summary\")");
  command->add_option("--junit", options->junit_path, "Write JUnit XML for CI servers here (atomically)");
  command->add_flag("--update", options->update,
                    "Rewrite the manifest's expected values with the measured ones and print the diff");
  command->add_option("--case", options->cases, "Run only this case (repeatable)");
  command->add_flag("--list", options->list,
                    "Print the cases that would run (templates expanded, --shard and --case applied) and exit");
  command->add_option("--data", options->data_dir, "{data} directory (default: the manifest's directory)");
  command->add_option("--tools", options->tools_dir,
                      "Directory of valvemap, sysid, valvesim (default: this executable's)");
  command->add_option("--work", options->work_dir,
                      "Run cases in DIR/<case> and keep their outputs (default: a removed temporary dir)");
  cli::AddOutputOptions(*command, options->output);
  return [options] { return RunRegress(*options, std::cout); };
}

}  // namespace valvemap
