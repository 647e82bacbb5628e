#include "sysid/kinematics_command.h"

#include <filesystem>
#include <iostream>
#include <memory>
#include <numbers>
#include <sstream>

#include "kinematics/arm_document.h"
#include "kinematics/arm_fit.h"
#include "kinematics/arm_fit_document.h"
#include "orifice/piston_areas.h"
#include "plot/plot.h"
#include "stage/stage_record.h"
#include "sysid/commands.h"
#include "sysid/sysid_common.h"

namespace valvemap {
namespace {

constexpr const char* kKinematicsTool = "sysid kinematics";
constexpr double kDegree_rad = std::numbers::pi / 180.0;

// Fig. 4.6: measured (differentiated LVDT) and computed (eq 4.21) actuator velocity over time.
Expected<void> PlotVelocities(const std::string& directory, const ArmFit& fit) {
  plot::Chart chart;
  chart.title = "Velocity check (Fig. 4.6): eq 4.21 against the differentiated LVDT";
  chart.x_axis = {"time", "s"};
  chart.y_axis = {"actuator velocity", "mm/s", 1e3};
  double start_s = 0.0;
  for (const ArmVelocityTrace& trace : fit.traces) {
    plot::Series measured{
        .label = fit.traces.size() == 1 ? "measured (LVDT)" : "", .color = plot::SeriesColor(0), .line_width = 3};
    plot::Series computed{
        .label = fit.traces.size() == 1 ? "computed (eq 4.21)" : "", .color = plot::SeriesColor(1), .line_width = 1};
    for (std::size_t k = 0; k < trace.measured_m_per_s.size(); ++k) {
      const double t = start_s + static_cast<double>(k) * trace.ts_s;
      measured.x.push_back(t);
      measured.y.push_back(trace.measured_m_per_s[k]);
      computed.x.push_back(t);
      computed.y.push_back(trace.predicted_m_per_s[k]);
    }
    start_s += static_cast<double>(trace.measured_m_per_s.size()) * trace.ts_s;
    chart.series.push_back(std::move(measured));
    chart.series.push_back(std::move(computed));
  }
  std::error_code error;
  std::filesystem::create_directories(directory, error);
  if (error) return BadInput("cannot create the figure folder " + directory + ": " + error.message());
  return plot::WriteChartPng(chart, (std::filesystem::path(directory) / "kinematics-velocity.png").string());
}

std::string ParameterLine(const ArmParameterEstimate& p) {
  const bool angle = p.name == "angle_offset_rad";
  const double shown = angle ? 1.0 / kDegree_rad : 1e3;  // deg, mm
  const std::string unit = angle ? "deg" : "mm";
  std::string line = "  " + p.label + ": ";
  if (p.determined) {
    return line + sysid::WithInterval(p.value * shown, *p.standard_error * shown, *p.half_width_95 * shown, unit) +
           "\n";
  }
  line += "not determined by these recordings";
  if (p.relative_half_width_95 > 0.0) {
    line += " (95 % interval +- " + WithUnit(100.0 * p.relative_half_width_95, "%", 2) + " of its scale " +
            WithUnit(p.scale * shown, unit, 3) + ")";
  }
  return line + "\n";
}

}  // namespace

int RunKinematicsFit(const KinematicsFitCommandOptions& options, std::ostream& out) {
  if (options.files.empty())
    return cli::ReportError(kKinematicsTool, {Error::Kind::kUsage, "no recordings of the arm given"});
  ArmFitOptions fit_options;
  if (options.longer_link != "ac" && options.longer_link != "bc") {
    return cli::ReportError(kKinematicsTool,
                            {Error::Kind::kUsage, "--longer-link " + options.longer_link + ": expected ac or bc"});
  }
  fit_options.longer_link = options.longer_link == "ac" ? LongerLink::kAc : LongerLink::kBc;
  fit_options.determined_fraction = options.determined_pct / 100.0;
  fit_options.slope_half_window = options.slope_half_window;
  if (!options.range_deg.empty()) {
    if (options.range_deg.size() != 2)
      return cli::ReportError(kKinematicsTool, {Error::Kind::kUsage, "--range-deg: expected MIN,MAX"});
    fit_options.range_rad =
        std::array<double, 2>{options.range_deg[0] * kDegree_rad, options.range_deg[1] * kDegree_rad};
  }
  if (Expected<void> valid = fit_options.Validate(); !valid) return cli::ReportError(kKinematicsTool, valid.error());
  const PistonAreaOptions area_options{options.piston_area_m2, options.rod_area_m2};
  if (Expected<void> valid = area_options.Validate(); !valid) return cli::ReportError(kKinematicsTool, valid.error());

  Expected<ReadOptions> read = options.ingest.ToReadOptions();
  if (!read) return cli::ReportError(kKinematicsTool, read.error());
  Expected<std::vector<Recording>> recordings = cli::ReadRecordings(kKinematicsTool, options.files, *read, std::cerr);
  if (!recordings) return cli::ReportError(kKinematicsTool, recordings.error());
  std::vector<ArmRecording> arm_recordings;
  for (const Recording& recording : *recordings) {
    Expected<StageRecord> record =
        ToStageRecord(recording, RecordColumns{options.theta, options.cylinder, std::nullopt});
    if (!record) return cli::ReportError(kKinematicsTool, record.error());
    arm_recordings.push_back({record->name, record->ts_s, record->input, record->output});
  }
  Expected<PistonAreas> areas = ResolvePistonAreas(recordings->front(), area_options);
  if (!areas) return cli::ReportError(kKinematicsTool, areas.error());
  Expected<ArmFit> fit = FitArmKinematics(arm_recordings, fit_options);
  if (!fit) return cli::ReportError(kKinematicsTool, fit.error());
  if (!options.plot_dir.empty()) {
    if (Expected<void> plotted = PlotVelocities(options.plot_dir, *fit); !plotted)
      return cli::ReportError(kKinematicsTool, plotted.error());
  }

  std::ostringstream table;
  table << kKinematicsTool << ": single-link geometry (eqs 4.1-4.21) from " << fit->traces.size() << " recording(s), "
        << fit->samples << " samples over " << WithUnit(fit->recorded_min_rad / kDegree_rad, "deg", 4) << " .. "
        << WithUnit(fit->recorded_max_rad / kDegree_rad, "deg", 4) << "\n";
  for (const ArmParameterEstimate& p : fit->parameters) table << ParameterLine(p);
  table << "  " << LinkOrderText(fit_options.longer_link) << "\n";
  if (!fit->identifiability.identifiable) {
    table << "  the data do not determine the direction " << fit->identifiability.unidentifiable
          << " (singular value ratio " << WithUnit(fit->identifiability.reciprocal_condition, "", 3) << " < "
          << WithUnit(kMinReciprocalCondition, "", 3) << ")\n";
  }
  table << "  weakest combination: " << fit->weakest_combination << " (scaled): moving along it by "
        << WithUnit(options.determined_pct, "%", 3) << " of the scales changes the angle by "
        << WithUnit(fit->weakest_rms_change_rad / kDegree_rad, "deg", 2) << " RMS\n";
  table << "  eq 4.11 inverted at the LVDT's lengths reproduces the RVDT to "
        << WithUnit(fit->angle_rms_rad / kDegree_rad, "deg", 3) << " RMS\n";
  table << "  actuator velocity from the angular velocity (eq 4.21) against the differentiated LVDT: fit "
        << WithUnit(fit->velocity.fit_pct, "%", 4) << ", RMS " << WithUnit(fit->velocity.rms * 1e3, "mm/s", 3) << "\n";
  table << "  range " << WithUnit(fit->theta_min_rad / kDegree_rad, "deg", 4) << " .. "
        << WithUnit(fit->theta_max_rad / kDegree_rad, "deg", 4)
        << (fit->range_from_recordings ? " (recorded)" : " (--range-deg)") << ", piston area "
        << WithUnit(areas->blank_m2 * 1e6, "mm^2", 5) << " (" << areas->blank_from << ")\n";

  const ArmAreas arm_areas{areas->blank_m2, areas->rod_m2, areas->blank_from};
  const nlohmann::json provenance_options{{"theta", options.theta},
                                          {"cyl", options.cylinder},
                                          {"longer_link", options.longer_link},
                                          {"determined_pct", options.determined_pct},
                                          {"range_deg", options.range_deg},
                                          {"slope_half_window", options.slope_half_window},
                                          {"min_fit_pct", options.min_fit_pct},
                                          {"ingest", options.ingest.ToJson()}};
  Expected<nlohmann::ordered_json> document = sysid::MakeDocument(
      kArmKind, kKinematicsTool, options.files, provenance_options, ArmFitBody(*fit, fit_options, arm_areas));
  if (!document) return cli::ReportError(kKinematicsTool, document.error());
  return sysid::DeliverChecked(kKinematicsTool, options.output_options, *document, table.str(), out,
                               fit->velocity.fit_pct, options.min_fit_pct, fit->summary.IsSolutionUsable());
}

cli::Runner SetupKinematicsFitCommand(CLI::App& tool) {
  auto options = std::make_shared<KinematicsFitCommandOptions>();
  CLI::App* command = tool.add_subcommand(
      "kinematics",
      "Arm geometry (eqs 4.1-4.21: l_BC, l_AC, LVDT zero, angle offset) from the RVDT and the cylinder LVDT, "
      "with what the data determine and the velocity check of Fig. 4.6");
  command->add_option("files", options->files, "Recordings of the arm moving over its range (CSV, MAT or HDF5)");
  command->add_option("--theta", options->theta, "Arm angle column (RVDT)")->capture_default_str();
  command->add_option("--cyl", options->cylinder, "Actuator extension column (cylinder LVDT)")->capture_default_str();
  command
      ->add_option("--longer-link", options->longer_link,
                   "Which link is the longer, ac or bc (eq 4.11 is symmetric in l_BC and l_AC: the data cannot tell)")
      ->capture_default_str();
  command
      ->add_option("--determined-pct", options->determined_pct,
                   "A parameter is reported when its 95 % interval is within this % of its value (lengths) or of 1 rad "
                   "(angle offset)")
      ->capture_default_str();
  command
      ->add_option("--range-deg", options->range_deg,
                   "Range of motion MIN,MAX [deg] written with the geometry "
                   "(default: the recorded extremes)")
      ->delimiter(',');
  command
      ->add_option("--slope-half-window", options->slope_half_window,
                   "Samples each side of the centred slopes of the velocity check")
      ->capture_default_str();
  command->add_option("--min-fit", options->min_fit_pct, "Failed check (exit 1) when the velocity fit % is below this")
      ->capture_default_str();
  command->add_option("--piston-area-m2", options->piston_area_m2,
                      "Blank-side piston area [m^2] (default: the recordings' '# piston_area_m2' metadata)");
  command->add_option("--rod-area-m2", options->rod_area_m2,
                      "Rod-side area [m^2] (default: '# rod_area_m2' metadata, if any)");
  command->add_option("--plot", options->plot_dir,
                      "Write the velocity check (kinematics-velocity.png, as Fig. 4.6) to this folder");
  cli::AddIngestOptions(*command, options->ingest);
  sysid::AddDocumentOptions(*command, options->output_options);
  return [options] { return RunKinematicsFit(*options, std::cout); };
}

}  // namespace valvemap
