#include "frf/welch_estimate.h"

#include <fftw3.h>

#include <algorithm>
#include <cmath>
#include <complex>
#include <memory>
#include <numbers>

namespace valvemap {
namespace {

constexpr int kMinSegments = 8;  // the automatic segment length keeps at least this many
constexpr std::size_t kMinSegmentSamples = 16;

// Segments of L samples every `hop` in n samples.
std::size_t SegmentCount(std::size_t n, std::size_t length, std::size_t hop) {
  return n < length ? 0 : (n - length) / hop + 1;
}

std::size_t AutomaticSegmentLength(std::size_t shortest, double overlap) {
  std::size_t length = kMinSegmentSamples;
  while (true) {
    const std::size_t next = 2 * length;
    const auto hop =
        std::max<std::size_t>(1, static_cast<std::size_t>(std::llround(static_cast<double>(next) * (1.0 - overlap))));
    if (SegmentCount(shortest, next, hop) < kMinSegments) return length;
    length = next;
  }
}

// The Welch sums of one record set: G_uu, G_yy, G_uy (conj(U) Y) per bin, unnormalised (the
// common scale cancels in H1 and the coherence; the input power is scaled to unit^2/Hz).
struct Spectra {
  std::vector<double> uu, yy;
  std::vector<std::complex<double>> uy;
  std::size_t segments = 0;
};

// RAII for an FFTW real-to-complex plan and its buffers.
class RealTransform {
 public:
  explicit RealTransform(std::size_t length)
      : length_(length),
        in_(fftw_alloc_real(length)),
        out_(fftw_alloc_complex(length / 2 + 1)),
        // FFTW_ESTIMATE: no timing measurements, so the plan (and the bits) are reproducible.
        plan_(fftw_plan_dft_r2c_1d(static_cast<int>(length), in_, out_, FFTW_ESTIMATE)) {}
  ~RealTransform() {
    fftw_destroy_plan(plan_);
    fftw_free(in_);
    fftw_free(out_);
  }
  RealTransform(const RealTransform&) = delete;
  RealTransform& operator=(const RealTransform&) = delete;
  double* input() { return in_; }
  std::complex<double> bin(std::size_t k) const { return {out_[k][0], out_[k][1]}; }
  void Execute() { fftw_execute(plan_); }
  std::size_t bins() const { return length_ / 2 + 1; }

 private:
  std::size_t length_;
  double* in_;
  fftw_complex* out_;
  fftw_plan plan_;
};

Spectra WelchSums(const std::vector<IoRecord>& records, std::size_t length, std::size_t hop) {
  RealTransform u_fft(length), y_fft(length);
  std::vector<double> window(length);
  for (std::size_t i = 0; i < length; ++i) {
    window[i] = 0.5 - 0.5 * std::cos(2.0 * std::numbers::pi * static_cast<double>(i) / static_cast<double>(length));
  }
  Spectra sums{std::vector<double>(u_fft.bins()), std::vector<double>(u_fft.bins()),
               std::vector<std::complex<double>>(u_fft.bins()), 0};
  // One segment: mean removed (a level or drift of the record is no excitation), windowed.
  const auto load = [&](std::span<const double> values, RealTransform& fft) {
    double mean = 0.0;
    for (const double v : values) mean += v;
    mean /= static_cast<double>(values.size());
    for (std::size_t i = 0; i < length; ++i) fft.input()[i] = window[i] * (values[i] - mean);
    fft.Execute();
  };
  for (const IoRecord& record : records) {
    const std::size_t count = SegmentCount(record.u.size(), length, hop);
    for (std::size_t s = 0; s < count; ++s) {
      load(record.u.subspan(s * hop, length), u_fft);
      load(record.y.subspan(s * hop, length), y_fft);
      for (std::size_t k = 0; k < u_fft.bins(); ++k) {
        const std::complex<double> u = u_fft.bin(k), y = y_fft.bin(k);
        sums.uu[k] += std::norm(u);
        sums.yy[k] += std::norm(y);
        sums.uy[k] += std::conj(u) * y;
      }
    }
    sums.segments += count;
  }
  return sums;
}

double Wrap(double angle) { return std::remainder(angle, 2.0 * std::numbers::pi); }

}  // namespace

double FrequencyPoint::real() const { return magnitude * std::cos(phase_rad); }
double FrequencyPoint::imag() const { return magnitude * std::sin(phase_rad); }

std::size_t FrequencyResponseEstimate::reliable_points() const {
  return static_cast<std::size_t>(
      std::count_if(points.begin(), points.end(), [](const FrequencyPoint& p) { return p.reliable; }));
}

Expected<void> WelchOptions::Validate() const {
  if (segment_samples != 0 && segment_samples < kMinSegmentSamples) {
    return UsageError("--segment must be 0 (automatic) or at least " + std::to_string(kMinSegmentSamples) + " samples");
  }
  if (!(overlap >= 0.0 && overlap < 1.0)) return UsageError("--overlap must be in [0, 1)");
  if (points_per_decade < 1 || points_per_decade > 200) return UsageError("--points-per-decade must be in 1..200");
  if (!(min_coherence >= 0.0 && min_coherence <= 1.0)) return UsageError("--min-coherence must be in [0, 1]");
  if (!(band_low_hz >= 0.0) || !(band_high_hz >= 0.0) || (band_high_hz > 0.0 && band_high_hz <= band_low_hz)) {
    return UsageError("--band-hz must be LOW,HIGH with 0 <= LOW < HIGH (0 for either end: from the input's spectrum)");
  }
  return {};
}

Expected<FrequencyResponseEstimate> EstimateFrequencyResponse(const std::vector<IoRecord>& records, double ts_s,
                                                              const WelchOptions& options) {
  VALVEMAP_CHECK(!records.empty() && ts_s > 0.0);
  if (Expected<void> valid = options.Validate(); !valid) return std::unexpected(valid.error());
  std::size_t shortest = records.front().u.size();
  for (const IoRecord& record : records) {
    if (record.u.size() != record.y.size()) return BadInput(record.name + ": input and output differ in length");
    shortest = std::min(shortest, record.u.size());
  }
  const std::size_t length =
      options.segment_samples != 0 ? options.segment_samples : AutomaticSegmentLength(shortest, options.overlap);
  const auto hop = std::max<std::size_t>(
      1, static_cast<std::size_t>(std::llround(static_cast<double>(length) * (1.0 - options.overlap))));
  for (const IoRecord& record : records) {
    if (record.u.size() < length) {
      return BadInput(record.name + ": " + std::to_string(record.u.size()) + " samples, shorter than one segment of " +
                      std::to_string(length));
    }
  }
  const Spectra sums = WelchSums(records, length, hop);

  FrequencyResponseEstimate estimate;
  estimate.segment_samples = length;
  estimate.overlap = options.overlap;
  estimate.segments = sums.segments;
  estimate.ts_s = ts_s;
  estimate.resolution_hz = 1.0 / (static_cast<double>(length) * ts_s);
  // One-sided PSD scale of the input: 2 / (fs sum w^2) per segment, Hann sum w^2 = 3 L / 8.
  const double psd_scale = 2.0 * ts_s / (0.375 * static_cast<double>(length) * static_cast<double>(sums.segments));

  // Log grid from the first bin above DC to Nyquist.
  const double ratio = std::pow(10.0, 1.0 / options.points_per_decade);
  const double half_band = std::sqrt(ratio);
  const std::size_t last_bin = sums.uu.size() - 1;
  const double nyquist = static_cast<double>(last_bin) * estimate.resolution_hz;
  const int first_exponent =
      static_cast<int>(std::ceil(std::log10(estimate.resolution_hz) * options.points_per_decade - 1e-9));
  for (int e = first_exponent;; ++e) {
    const double f = std::pow(10.0, static_cast<double>(e) / options.points_per_decade);
    if (f > nyquist * (1.0 + 1e-12)) break;
    const auto lo = static_cast<std::size_t>(std::max(1.0, std::ceil(f / half_band / estimate.resolution_hz - 1e-9)));
    const auto hi =
        std::min(last_bin, static_cast<std::size_t>(std::floor(f * half_band / estimate.resolution_hz + 1e-9)));
    if (lo > hi) continue;
    double uu = 0.0, yy = 0.0, f_uu = 0.0;
    std::complex<double> uy = 0.0;
    for (std::size_t k = lo; k <= hi; ++k) {
      uu += sums.uu[k], yy += sums.yy[k], uy += sums.uy[k];
      f_uu += static_cast<double>(k) * estimate.resolution_hz * sums.uu[k];
    }
    // No excitation, no response or no correlation at all: no estimate (and no log of zero).
    if (!(uu > 0.0) || !(yy > 0.0) || !(std::abs(uy) > 0.0)) continue;
    FrequencyPoint point;
    // The band's estimate belongs to where its input power is: a multisine's line can sit 6 %
    // from the grid frequency, and a chirp's power falls as 1/f across the band.
    point.f_hz = f_uu / uu;
    const std::complex<double> h = uy / uu;
    point.magnitude = std::abs(h);
    point.phase_rad = std::arg(h);
    point.coherence = std::clamp(std::norm(uy) / (uu * yy), 0.0, 1.0);
    point.averages = static_cast<double>(sums.segments * (hi - lo + 1));
    point.random_error = point.coherence > 0.0
                             ? std::sqrt(1.0 - point.coherence) / std::sqrt(point.coherence * 2.0 * point.averages)
                             : 1.0;
    point.input_power = uu * psd_scale / static_cast<double>(hi - lo + 1);
    estimate.points.push_back(point);
  }
  if (estimate.points.empty()) return BadInput(records.front().name + ": the input has no excitation above DC");

  // The excitation band.
  double peak_power = 0.0;
  for (const FrequencyPoint& p : estimate.points) peak_power = std::max(peak_power, p.input_power);
  double found_low = nyquist, found_high = 0.0;
  for (const FrequencyPoint& p : estimate.points) {
    if (p.input_power >= kExcitationFloor * peak_power)
      found_low = std::min(found_low, p.f_hz), found_high = std::max(found_high, p.f_hz);
  }
  estimate.band_low_hz = options.band_low_hz > 0.0 ? options.band_low_hz : found_low;
  estimate.band_high_hz = options.band_high_hz > 0.0 ? options.band_high_hz : found_high;
  for (FrequencyPoint& p : estimate.points) {
    p.excited = p.f_hz >= estimate.band_low_hz * (1.0 - 1e-9) && p.f_hz <= estimate.band_high_hz * (1.0 + 1e-9) &&
                p.input_power >= kExcitationFloor * peak_power;
    p.reliable = p.excited && p.coherence >= options.min_coherence;
  }

  // Unwrap the phase outward from the first reliable point (its principal value), so that a
  // noisy, unreliable point below the band cannot shift the whole curve by 360 degrees.
  const auto anchor =
      std::find_if(estimate.points.begin(), estimate.points.end(), [](const FrequencyPoint& p) { return p.reliable; });
  const std::size_t a =
      anchor == estimate.points.end() ? 0 : static_cast<std::size_t>(anchor - estimate.points.begin());
  std::vector<double> raw;
  for (const FrequencyPoint& p : estimate.points) raw.push_back(p.phase_rad);
  for (std::size_t i = a + 1; i < raw.size(); ++i) {
    estimate.points[i].phase_rad = estimate.points[i - 1].phase_rad + Wrap(raw[i] - raw[i - 1]);
  }
  for (std::size_t i = a; i-- > 0;)
    estimate.points[i].phase_rad = estimate.points[i + 1].phase_rad + Wrap(raw[i] - raw[i + 1]);
  return estimate;
}

}  // namespace valvemap
