#include "frf/frf_analysis.h"

#include <cmath>
#include <fstream>
#include <limits>
#include <numbers>
#include <opencv2/core.hpp>
#include <sstream>

#include "base/json_document.h"
#include "plot/plot.h"

namespace valvemap {
namespace {

constexpr double kBandSigmas = 2.0;  // the figure's confidence band: +- 2 sigma (about 95 %)
constexpr int kCurvePointsPerDecade = 100;

nlohmann::ordered_json OrNull(const CrossingFrequency& c, bool se) {
  if (!c.found) return nullptr;
  return se ? c.se_hz : c.f_hz;
}

nlohmann::ordered_json Poles(const TransferFunction& g) {
  nlohmann::ordered_json poles = nlohmann::ordered_json::array();
  for (const auto& p : g.Poles()) poles.push_back({p.real(), p.imag()});
  return poles;
}

// The log-spaced frequencies the model curves are drawn at: the estimate's whole grid.
std::vector<double> CurveFrequencies(const FrequencyResponseEstimate& estimate) {
  std::vector<double> f;
  const double lo = estimate.points.front().f_hz, hi = estimate.points.back().f_hz;
  const int n = std::max(2, static_cast<int>(std::ceil(std::log10(hi / lo) * kCurvePointsPerDecade)) + 1);
  for (int i = 0; i < n; ++i) f.push_back(lo * std::pow(hi / lo, static_cast<double>(i) / (n - 1)));
  return f;
}

// Unwrapped phase [deg] of a model along `f`, from its DC phase.
std::vector<double> ModelPhase_deg(const TransferFunction& g, double delay_s, const std::vector<double>& f) {
  std::vector<double> phase;
  double unwrapped = g.DcGain() >= 0.0 ? 0.0 : std::numbers::pi, previous = unwrapped;
  for (const double x : f) {
    const double arg = std::arg(ModelResponse(g, delay_s, x));
    unwrapped += std::remainder(arg - previous, 2.0 * std::numbers::pi);
    previous = arg;
    phase.push_back(unwrapped * kRadian_deg);
  }
  return phase;
}

Expected<double> Number(const nlohmann::ordered_json& document, const std::string& field, const std::string& path) {
  if (!document.contains(field) || !document[field].is_number())
    return BadInput(path + ": missing number \"" + field + "\"");
  return document[field].get<double>();
}

// ReadTimeDomainModel without the guard against fields of the wrong type.
Expected<TimeDomainModel> ReadTimeDomainModelFields(const std::string& path);

}  // namespace

Expected<void> FrfOptions::Validate() const {
  if (Expected<ProcessModelSpec> spec = ProcessModelSpecFromString(model); !spec) return std::unexpected(spec.error());
  return welch.Validate();
}

Expected<FrfAnalysis> AnalyseFrequencyResponse(const std::vector<IoRecord>& records, double ts_s,
                                               const FrfOptions& options,
                                               const std::optional<TimeDomainModel>& time_domain) {
  Expected<ProcessModelSpec> spec = ProcessModelSpecFromString(options.model);
  if (!spec) return std::unexpected(spec.error());
  Expected<FrequencyResponseEstimate> estimate = EstimateFrequencyResponse(records, ts_s, options.welch);
  if (!estimate) return std::unexpected(estimate.error());
  FrfAnalysis analysis;
  analysis.estimate = std::move(*estimate);
  analysis.crossings = EstimateCrossings(analysis.estimate);
  // The models' crossings are searched over the grid widened a decade each way.
  const double f_lo = 0.1 * analysis.estimate.points.front().f_hz, f_hi = 10.0 * analysis.estimate.points.back().f_hz;
  Expected<FrequencyFit> fit = FitFrequencyResponse(analysis.estimate, *spec);
  if (fit) {
    analysis.fit = std::move(*fit);
    const TransferFunction fitted = analysis.fit->model.ToTransferFunction();
    if (std::isfinite(fitted.DcGain()) && fitted.DcGain() != 0.0) {
      analysis.fit_crossings = ModelCrossings(fitted, analysis.fit->model.delay_s(), f_lo, f_hi);
    }
  } else {
    analysis.fit_note = "no fit: " + fit.error().message;
  }
  std::vector<std::span<const double>> outputs;
  for (const IoRecord& record : records) outputs.push_back(record.y);
  analysis.rate_limit = CheckRateLimit(outputs, ts_s);
  if (time_domain) {
    analysis.time_domain = time_domain;
    analysis.time_domain_crossings = ModelCrossings(time_domain->g, time_domain->delay_s, f_lo, f_hi);
  }
  return analysis;
}

Expected<TimeDomainModel> ReadTimeDomainModel(const std::string& path) {
  try {
    return ReadTimeDomainModelFields(path);
  } catch (const nlohmann::json::exception& error) {
    // A field of the wrong type (a string for a coefficient, ...).
    return BadInput(path + ": a model field is not of its type (" + error.what() + ")");
  }
}

namespace {

Expected<TimeDomainModel> ReadTimeDomainModelFields(const std::string& path) {
  std::ifstream file(path, std::ios::binary);
  if (!file) return BadInput("cannot open " + path);
  std::ostringstream text;
  text << file.rdbuf();
  // The schema decides which fields hold the dynamics; ParseDocument gives the located errors.
  std::string kind;
  for (const char* candidate : {"process-model", "primary-stage", "main-stage"}) {
    if (text.str().find(std::string("\"valvemap/") + candidate + "/") != std::string::npos) kind = candidate;
  }
  if (kind.empty()) kind = "process-model";  // its message names the schema expected
  Expected<nlohmann::ordered_json> document = ParseDocument(text.str(), path, kind, 1);
  if (!document) return std::unexpected(document.error());
  TimeDomainModel model{path, (*document)["schema"].get<std::string>(), {}, 0.0};
  if (kind == "process-model") {
    if (!document->contains("numerator") || !document->contains("denominator")) {
      return BadInput(path +
                      ": no \"numerator\" and \"denominator\" (an ARX model is discrete: refit a process model, "
                      "e.g. --model p2d)");
    }
    model.g = {(*document)["numerator"].get<std::vector<double>>(),
               (*document)["denominator"].get<std::vector<double>>()};
    Expected<double> delay = Number(*document, "delay_s", path);
    if (!delay) return std::unexpected(delay.error());
    model.delay_s = *delay;
  } else if (kind == "primary-stage") {
    Expected<double> tau = Number(*document, "tau_s", path);
    if (!tau) return std::unexpected(tau.error());
    Expected<double> delay = Number(*document, "delay_s", path);
    if (!delay) return std::unexpected(delay.error());
    model.g = {{1.0}, {*tau, 1.0}};
    model.delay_s = *delay;
  } else {
    if (!document->contains("poles_rad_s") || !(*document)["poles_rad_s"].is_array()) {
      return BadInput(path + ": missing \"poles_rad_s\"");
    }
    // Monic real polynomial from the poles (pairs stored as [re, im] and [re, -im]).
    std::vector<std::complex<double>> polynomial{1.0};
    for (const auto& pole : (*document)["poles_rad_s"]) {
      const std::complex<double> p(pole.at(0).get<double>(), pole.at(1).get<double>());
      std::vector<std::complex<double>> next(polynomial.size() + 1, 0.0);
      for (std::size_t i = 0; i < polynomial.size(); ++i) next[i] += polynomial[i], next[i + 1] -= p * polynomial[i];
      polynomial = next;
    }
    std::vector<double> denominator;
    for (const auto& c : polynomial) denominator.push_back(c.real());
    model.g = {{denominator.back()}, denominator};  // unit DC gain: the figures are relative
  }
  if (!model.g.IsStable() || !std::isfinite(model.g.DcGain()) || model.g.DcGain() == 0.0) {
    return BadInput(path + ": the model is not stable with a finite, non-zero DC gain: no -3 dB or -90 deg frequency");
  }
  return model;
}

}  // namespace

nlohmann::ordered_json FrfBody(const FrfAnalysis& a, const FrfOptions& options, const FrfLabels& labels,
                               std::size_t records) {
  const FrequencyResponseEstimate& e = a.estimate;
  nlohmann::ordered_json body;
  body["input"] = labels.input;
  body["output"] = labels.output;
  body["input_unit"] = labels.input_unit;
  body["output_unit"] = labels.output_unit;
  body["ts_s"] = e.ts_s;
  body["records"] = records;
  body["welch"] = {{"window", "hann"},
                   {"segment_samples", e.segment_samples},
                   {"overlap", e.overlap},
                   {"segments", e.segments},
                   {"resolution_hz", e.resolution_hz},
                   {"points_per_decade", options.welch.points_per_decade},
                   {"min_coherence", options.welch.min_coherence},
                   {"band_hz", {e.band_low_hz, e.band_high_hz}},
                   {"estimator", "H1 = G_uy / G_uu, coherence |G_uy|^2 / (G_uu G_yy)"}};
  body["bandwidth_3db_hz"] = OrNull(a.crossings.bandwidth_3db, false);
  body["bandwidth_3db_se_hz"] = OrNull(a.crossings.bandwidth_3db, true);
  body["phase_90_hz"] = OrNull(a.crossings.phase_90, false);
  body["phase_90_se_hz"] = OrNull(a.crossings.phase_90, true);
  body["reliable_points"] = e.reliable_points();
  nlohmann::ordered_json points = nlohmann::ordered_json::array();
  for (const FrequencyPoint& p : e.points) {
    points.push_back({{"f_hz", p.f_hz},
                      {"magnitude_db", 20.0 * std::log10(p.magnitude)},
                      {"phase_deg", p.phase_rad * kRadian_deg},
                      {"coherence", p.coherence},
                      {"reliable", p.reliable},
                      {"magnitude_error", p.random_error},
                      {"phase_se_deg", p.random_error * kRadian_deg}});
  }
  body["points"] = points;
  if (!a.fit) {
    body["fit"] = nullptr;
    body["fit_note"] = a.fit_note;
    body["fit_pct"] = nullptr;
  } else {
    const ProcessModel& m = a.fit->model;
    nlohmann::ordered_json parameters;
    const std::vector<std::string> names = m.spec.ParameterNames();
    for (std::size_t i = 0; i + 1 < names.size(); ++i) parameters[names[i]] = m.parameters[i];
    const TransferFunction g = m.ToTransferFunction();
    const std::complex<double> dominant = DominantPole(g);
    body["fit"] = {{"model", m.spec.ToString()},
                   {"parameters", parameters},
                   {"numerator", g.numerator},
                   {"denominator", g.denominator},
                   {"delay_s", m.delay_s()},
                   {"poles_rad_s", Poles(g)},
                   {"dominant_pole_rad_s", {dominant.real(), dominant.imag()}},
                   {"fit_pct", a.fit->fit_pct},
                   {"converged", a.fit->summary.IsSolutionUsable()},
                   {"bandwidth_3db_hz", OrNull(a.fit_crossings.bandwidth_3db, false)},
                   {"phase_90_hz", OrNull(a.fit_crossings.phase_90, false)},
                   {"method",
                    "weighted complex least squares on the reliable points, weight 1 / (eps |H|); "
                    "fit % = 100 (1 - ||H - G|| / ||H - mean H||)"}};
    body["fit_pct"] = a.fit->fit_pct;
  }
  if (a.time_domain) {
    body["time_domain_model"] = {{"source", a.time_domain->source},
                                 {"schema", a.time_domain->schema},
                                 {"bandwidth_3db_hz", OrNull(a.time_domain_crossings->bandwidth_3db, false)},
                                 {"phase_90_hz", OrNull(a.time_domain_crossings->phase_90, false)}};
  }
  body["rate_limit"] = {
      {"peak_rate_per_s", a.rate_limit.peak_rate},
      {"fraction_at_peak", a.rate_limit.fraction_at_peak},
      {"rate_limited", a.rate_limit.rate_limited},
      {"note", a.rate_limit.rate_limited ? "the output sat at its peak rate for much of the record (rate saturation): "
                                           "the figures are large-signal, not the linear response"
                                         : "no rate saturation seen"}};
  return body;
}

Expected<void> WriteBodeFigure(const FrfAnalysis& a, const FrfLabels& labels, const std::string& path) {
  const FrequencyResponseEstimate& e = a.estimate;
  const double nan = std::numeric_limits<double>::quiet_NaN();
  const double phase_reference_deg = ReferencePhase_rad(e) * kRadian_deg;
  std::vector<double> f, mag, mag_hi, mag_lo, ph, ph_hi, ph_lo, f_bad, mag_bad, ph_bad;
  for (const FrequencyPoint& p : e.points) {
    const double db = 20.0 * std::log10(p.magnitude), deg = p.phase_rad * kRadian_deg;
    const double db_sigma = kBandSigmas * 20.0 / std::numbers::ln10 * p.random_error;
    const double deg_sigma = kBandSigmas * p.random_error * kRadian_deg;
    f.push_back(p.f_hz);
    mag.push_back(p.reliable ? db : nan), mag_hi.push_back(p.reliable ? db + db_sigma : nan),
        mag_lo.push_back(p.reliable ? db - db_sigma : nan);
    ph.push_back(p.reliable ? deg : nan), ph_hi.push_back(p.reliable ? deg + deg_sigma : nan),
        ph_lo.push_back(p.reliable ? deg - deg_sigma : nan);
    if (!p.reliable) f_bad.push_back(p.f_hz), mag_bad.push_back(db), ph_bad.push_back(deg);
  }
  const plot::Axis frequency{"frequency f", "Hz", 1.0, plot::AxisScale::kLog};
  const std::string ratio_unit = labels.output_unit + "/" + labels.input_unit;
  plot::Chart amplitude{
      .title = "Bode: " + labels.input + " -> " + labels.output + " (amplitude, 20 log10 " + ratio_unit + ")",
      .x_axis = frequency,
      .y_axis = {"amplitude", "dB"},
      .width = 900,
      .height = 420};
  plot::Chart phase{.title = "phase", .x_axis = frequency, .y_axis = {"phase", "deg"}, .width = 900, .height = 420};
  amplitude.series.push_back({.label = "H1 +- 2 sigma", .x = f, .y = mag_hi, .color = plot::kSkyBlue, .line_width = 1});
  amplitude.series.push_back({.x = f, .y = mag_lo, .color = plot::kSkyBlue, .line_width = 1});
  amplitude.series.push_back({.label = "H1 estimate (reliable)",
                              .x = f,
                              .y = mag,
                              .color = plot::kBlue,
                              .style = plot::SeriesStyle::kLineAndMarkers});
  phase.series.push_back({.label = "H1 +- 2 sigma", .x = f, .y = ph_hi, .color = plot::kSkyBlue, .line_width = 1});
  phase.series.push_back({.x = f, .y = ph_lo, .color = plot::kSkyBlue, .line_width = 1});
  phase.series.push_back({.label = "H1 estimate (reliable)",
                          .x = f,
                          .y = ph,
                          .color = plot::kBlue,
                          .style = plot::SeriesStyle::kLineAndMarkers});
  if (!f_bad.empty()) {
    amplitude.series.push_back(
        {.label = "unreliable", .x = f_bad, .y = mag_bad, .color = plot::kGrey, .style = plot::SeriesStyle::kMarkers});
    phase.series.push_back(
        {.label = "unreliable", .x = f_bad, .y = ph_bad, .color = plot::kGrey, .style = plot::SeriesStyle::kMarkers});
  }
  const std::vector<double> curve_f = CurveFrequencies(e);
  const auto add_model = [&](const TransferFunction& g, double delay_s, const std::string& label, plot::Color color) {
    std::vector<double> db;
    for (const double x : curve_f) db.push_back(20.0 * std::log10(std::abs(ModelResponse(g, delay_s, x))));
    std::vector<double> deg = ModelPhase_deg(g, delay_s, curve_f);
    // Drawn on the estimate's phase branch.
    const double shift = 360.0 * std::round((phase_reference_deg - deg.front()) / 360.0);
    for (double& d : deg) d += shift;
    amplitude.series.push_back({.label = label, .x = curve_f, .y = db, .color = color});
    phase.series.push_back({.label = label, .x = curve_f, .y = deg, .color = color});
  };
  const double reference_db = [&] {
    for (const FrequencyPoint& p : e.points)
      if (p.reliable) return 20.0 * std::log10(p.magnitude);
    return nan;
  }();
  if (a.fit)
    add_model(a.fit->model.ToTransferFunction(), a.fit->model.delay_s(), "fit " + a.fit->model.spec.ToString(),
              plot::kVermillion);
  if (a.time_domain) {
    // A time-domain model of unit DC gain is drawn at the estimate's low-frequency level.
    TransferFunction g = a.time_domain->g;
    const double level = std::pow(10.0, reference_db / 20.0) / std::abs(g.DcGain());
    for (double& c : g.numerator) c *= std::isfinite(level) ? level : 1.0;
    add_model(g, a.time_domain->delay_s, "time-domain model", plot::kGreen);
  }
  // The marks: the -3 dB level and the -90 degree lag as horizontal lines, each crossing as a
  // vertical line.
  const std::vector<double> ends{curve_f.front(), curve_f.back()};
  if (std::isfinite(reference_db)) {
    amplitude.series.push_back({.label = "-3 dB",
                                .x = ends,
                                .y = {reference_db - kBandwidthDrop_dB, reference_db - kBandwidthDrop_dB},
                                .color = plot::kOrange,
                                .line_width = 1});
  }
  phase.series.push_back({.label = "-90 deg",
                          .x = ends,
                          .y = {phase_reference_deg - kPhaseLag_deg, phase_reference_deg - kPhaseLag_deg},
                          .color = plot::kPurple,
                          .line_width = 1});
  const auto vertical = [](plot::Chart& chart, const CrossingFrequency& c, plot::Color color,
                           const std::vector<double>& y) {
    if (!c.found) return;
    double lo = std::numeric_limits<double>::infinity(), hi = -lo;
    for (const double v : y)
      if (std::isfinite(v)) lo = std::min(lo, v), hi = std::max(hi, v);
    if (std::isfinite(lo))
      chart.series.push_back({.x = {c.f_hz, c.f_hz}, .y = {lo, hi}, .color = color, .line_width = 1});
  };
  vertical(amplitude, a.crossings.bandwidth_3db, plot::kOrange, mag);
  vertical(phase, a.crossings.phase_90, plot::kPurple, ph);
  cv::Mat image;
  cv::vconcat(plot::RenderChart(amplitude), plot::RenderChart(phase), image);
  return plot::WritePng(image, path);
}

}  // namespace valvemap
