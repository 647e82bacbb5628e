// The H1 frequency-response estimate of an input/output record by Welch averaging (Bendat &
// Piersol, Random Data, 4th ed., Sec. 9.2): the record is cut into segments of L samples
// overlapping by a fraction (default 1/2), each with its mean removed and a Hann window applied,
// transformed with FFTW, and the auto- and cross-spectra averaged over segments (and over the
// records given, which must share their sample period):
//   H1(f) = G_uy(f) / G_uu(f),   gamma^2(f) = |G_uy|^2 / (G_uu G_yy)
// The raw bins are then averaged in bands around a log-spaced grid (each grid frequency f takes
// the bins in [f / r, f r], r = 10^(1 / (2 points_per_decade))); a grid point whose band holds
// no bin is dropped. Each point is placed at its band's input-power-weighted mean frequency
// (sum f G_uu / sum G_uu), where the estimate it holds was excited. The number of averages behind a point is n_d =
// segments x bins in its band; adjacent Hann bins and half-overlapped segments are partly correlated, so n_d overstates
// the independent averages and the errors below are somewhat optimistic. Normalised random error of |H| (Bendat &
// Piersol eq 9.65): eps = sqrt(1 - gamma^2) /
// (|gamma| sqrt(2 n_d)); the standard deviation of the phase is eps radians (eq 9.66).
// Units: the frequency in Hz, H in output unit per input unit (SI).
#pragma once

#include <span>
#include <string>
#include <vector>

#include "base/error.h"

namespace valvemap {

struct WelchOptions {
  std::size_t segment_samples = 0;  // L; 0: the largest power of two giving >= 8 segments
  double overlap = 0.5;             // fraction of L shared by consecutive segments, [0, 1)
  int points_per_decade = 20;       // of the log-spaced output grid
  double min_coherence = 0.8;       // below it a point is unreliable
  // The excitation band [Hz]: points outside it are unreliable. 0 (either end): found from the
  // input's spectrum, the grid points whose input autospectrum is within kExcitationFloor of
  // its largest value.
  double band_low_hz = 0.0;
  double band_high_hz = 0.0;

  // kUsage error naming the option.
  Expected<void> Validate() const;
};

// Input autospectrum this far (power ratio, -40 dB) below its peak counts as not excited.
inline constexpr double kExcitationFloor = 1e-4;

struct FrequencyPoint {
  double f_hz = 0.0;          // the band's input-power-weighted mean frequency
  double magnitude = 0.0;     // |H1|, output unit per input unit
  double phase_rad = 0.0;     // unwrapped along the grid from the lowest point
  double coherence = 0.0;     // gamma^2 in [0, 1]
  double random_error = 0.0;  // eps: normalised random error of |H| (1 sigma)
  double averages = 0.0;      // n_d
  double input_power = 0.0;   // G_uu averaged over the band (input unit^2 / Hz)
  bool excited = false;       // inside the excitation band
  bool reliable = false;      // excited and coherence >= min_coherence
  double real() const;
  double imag() const;
};

// One input/output pair of equal length sampled every ts_s.
struct IoRecord {
  std::string name;
  std::span<const double> u;
  std::span<const double> y;
};

struct FrequencyResponseEstimate {
  std::vector<FrequencyPoint> points;  // ascending frequency
  std::size_t segment_samples = 0;
  double overlap = 0.0;
  std::size_t segments = 0;  // over all records
  double ts_s = 0.0;
  double resolution_hz = 0.0;  // 1 / (L ts)
  double band_low_hz = 0.0;    // the excitation band used
  double band_high_hz = 0.0;
  std::size_t reliable_points() const;
};

// kBadInput when a record is shorter than one segment (naming it) or u and y differ in length;
// kUsage for bad options. Precondition: records not empty, ts_s > 0.
Expected<FrequencyResponseEstimate> EstimateFrequencyResponse(const std::vector<IoRecord>& records, double ts_s,
                                                              const WelchOptions& options = {});

}  // namespace valvemap
