// Step responses of continuous-time models, sampled exactly (zero-order hold, lib/stage), and
// the settling time read from them.
#pragma once

#include <vector>

#include "stage/transfer_function.h"

namespace valvemap {

// Unit-step response of g from rest at t = 0, y(k ts_s) for k = 0..samples-1, computed by exact
// discretisation (so it equals the continuous response at the sample instants).
std::vector<double> StepResponse(const TransferFunction& g, double ts_s, int samples);

// 2 % settling time [s] of g's unit-step response: the last time |y(t) - y(inf)| exceeds
// 2 % of |y(inf)|, linearly interpolated between samples of ts_s. g must be stable with
// y(inf) = DcGain() != 0; the response is followed for `horizon_s`.
double SettlingTime(const TransferFunction& g, double ts_s, double horizon_s);

}  // namespace valvemap
