// The error of a centred least-squares slope (signal/centred_slope.h) used as a velocity, and the
// window that minimises it. For a window of N = 2 h + 1 samples at period dt:
//   noise   e_n(h) = sigma sqrt(12 / (N (N^2 - 1))) / dt      white position noise sigma
//   bias    e_b(h) = |v''| dt^2 (3 h^2 + 3 h - 1) / 30        the velocity's curvature v''
// (the slope of x = v t + a t^2 / 2 + v'' t^3 / 6 over the window is v + v'' dt^2
// sum j^4 / (6 sum j^2); the t^2 term cancels in a centred window, so the window adds no lag).
// Predicted velocity error e(h) = sqrt(e_n^2 + e_b^2); the best window balances the two terms,
// near N^7 = 14400 sigma^2 / (v''^2 dt^6) for large N.
#pragma once

namespace valvemap {

// e_n [unit/s] for position noise `sigma` [unit], `period_s` and half window `h` >= 1.
double SlopeNoise(double sigma, double period_s, int h);
// e_b [unit/s] for a velocity curvature `curvature` [unit/s^3] (>= 0).
double SlopeCurvatureBias(double curvature, double period_s, int h);
// sqrt(e_n^2 + e_b^2).
double PredictedSlopeError(double sigma, double curvature, double period_s, int h);

// The h in [1, max_half_window] with the least predicted error (the smallest such h on ties:
// 1 for noise-free data). Precondition: max_half_window >= 1.
int BestHalfWindow(double sigma, double curvature, double period_s, int max_half_window);

}  // namespace valvemap
