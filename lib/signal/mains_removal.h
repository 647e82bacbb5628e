// Removal of mains interference (50 or 60 Hz and harmonics) from a sampled signal: the hum is
// fitted by linear least squares as sine and cosine terms at the mains frequency and its
// harmonics, jointly with "nuisance" regressors that describe the wanted signal (a constant, a
// preliminary model response), and only the hum terms are subtracted. On a 0.1 s step record
// (thesis Sec. 2.2.1: 60 Hz on the primary-stage pressures) this neither delays nor rings the
// step, unlike a notch filter whose transient lasts as long as the record.
#pragma once

#include <optional>
#include <span>
#include <vector>

#include "base/error.h"

namespace valvemap {

struct MainsRemovalOptions {
  std::optional<double> frequency_Hz;  // 50 or 60; absent: whichever explains more of the signal
  int harmonics = 3;                   // fundamental and harmonics up to this order (below Nyquist)

  // kUsage error when the frequency is not positive or harmonics < 1.
  Expected<void> Validate() const;
};

struct MainsEstimate {
  double frequency_Hz = 0.0;
  std::vector<double> amplitudes;  // per harmonic, unit of the signal (peak)
  double removed_rms = 0.0;        // RMS of the subtracted hum, unit of the signal
};

// Estimates the hum in `signal` (sampled every ts_s) and subtracts it in place. `nuisance`
// columns have the size of the signal; a constant column is always added. kBadInput when the
// record holds less than one mains period or the sampling cannot resolve the fundamental.
Expected<MainsEstimate> RemoveMains(std::span<double> signal, double ts_s,
                                    const std::vector<std::vector<double>>& nuisance,
                                    const MainsRemovalOptions& options = {});

}  // namespace valvemap
