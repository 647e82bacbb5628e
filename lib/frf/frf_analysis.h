// The whole frequency-response analysis of input/output records: the H1 estimate
// (welch_estimate.h), its -3 dB and -90 degree frequencies (crossing_frequencies.h), the
// process model fitted to it (frequency_fit.h) with the same figures, the rate-limit check
// (rate_limit.h), and optionally the figures of a time-domain model document beside them.
//
// Document valvemap/frf/1 (FrfBody; the caller puts schema and provenance in front):
//   input, output, input_unit, output_unit, ts_s, records
//   welch {window "hann", segment_samples, overlap, segments, resolution_hz, points_per_decade,
//          min_coherence, band_hz [low, high]}
//   bandwidth_3db_hz, bandwidth_3db_se_hz, phase_90_hz, phase_90_se_hz (null when not crossed
//          between reliable points; se 1 sigma from the H1 random error)
//   reliable_points, points[] {f_hz, magnitude_db (20 log10 of output unit per input unit),
//          phase_deg, coherence, reliable, magnitude_error (eps, 1 sigma, fraction of |H|),
//          phase_se_deg}
//   fit (null, with fit_note, when too few points are reliable for the model) {model "p2d", parameters {gain, tp1_s,
//   ..., delay_s}, numerator, denominator
//          (descending powers of s), delay_s, poles_rad_s, dominant_pole_rad_s, fit_pct,
//          converged, bandwidth_3db_hz, phase_90_hz, method}
//   fit_pct (the same as fit.fit_pct; null without a fit)
//   time_domain_model {source, schema, bandwidth_3db_hz, phase_90_hz} (--model DOC)
//   rate_limit {peak_rate_per_s (output unit per second), fraction_at_peak, rate_limited,
//          note}
#pragma once

#include <nlohmann/json.hpp>
#include <optional>
#include <string>
#include <vector>

#include "base/error.h"
#include "frf/crossing_frequencies.h"
#include "frf/frequency_fit.h"
#include "frf/rate_limit.h"
#include "frf/welch_estimate.h"

namespace valvemap {

struct FrfOptions {
  WelchOptions welch;
  std::string model = "p2d";  // process model fitted to the estimate (ProcessModelSpecFromString)
  // kUsage error naming the bad field.
  Expected<void> Validate() const;
};

// A time-domain model read from a sysid document, reduced to its dynamics.
struct TimeDomainModel {
  std::string source;  // file
  std::string schema;
  TransferFunction g;
  double delay_s = 0.0;
};

struct FrfAnalysis {
  FrequencyResponseEstimate estimate;
  CrossingFigures crossings;
  // Absent when the estimate has too few reliable points for the model (fit_note says so).
  std::optional<FrequencyFit> fit;
  std::string fit_note;
  CrossingFigures fit_crossings;
  RateLimitCheck rate_limit;
  std::optional<TimeDomainModel> time_domain;
  std::optional<CrossingFigures> time_domain_crossings;
};

// kUsage for a bad model name or options, kBadInput from the estimate.
Expected<FrfAnalysis> AnalyseFrequencyResponse(const std::vector<IoRecord>& records, double ts_s,
                                               const FrfOptions& options,
                                               const std::optional<TimeDomainModel>& time_domain = std::nullopt);

// The dynamics of a valvemap/process-model/1 (numerator, denominator, delay_s),
// valvemap/primary-stage/1 with dynamics (1 / (tau_s s + 1), delay_s) or valvemap/main-stage/1
// (its poles_rad_s) document. kBadInput naming the file (file:line:column on a syntax error)
// or the missing field; an ARX process-model is refused (discrete time).
Expected<TimeDomainModel> ReadTimeDomainModel(const std::string& path);

struct FrfLabels {
  std::string input, output;            // column names
  std::string input_unit, output_unit;  // SI units
};

nlohmann::ordered_json FrfBody(const FrfAnalysis& analysis, const FrfOptions& options, const FrfLabels& labels,
                               std::size_t records);

// The Bode figure: amplitude [dB] and phase [deg] against log frequency, the estimate with its
// 2-sigma band (reliable points; unreliable ones as grey markers), the fitted model, the
// time-domain model when given, and the -3 dB and -90 degree marks. Written atomically.
Expected<void> WriteBodeFigure(const FrfAnalysis& analysis, const FrfLabels& labels, const std::string& path);

}  // namespace valvemap
